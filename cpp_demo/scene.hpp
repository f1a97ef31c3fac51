// The demo's scene: which motion each view shows, and the joints it draws.
// Shared by the demo and its checker, so both compute joints the same way.
#pragma once
#include "posewarp.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace demo {

/// The seven views of the thesis's Example1, and the jog.
enum View {
    WALK = 1,          // the keyframed walk
    SAMPLED = 2,       // the walk as sampled at 15 Hz (getRotation)
    PASS_BAND = 3,     // the band-summed walk, gains adjustable
    LOW_PASS = 4,      // one low-pass strand (band selectable)
    POSE = 5,          // the pose
    TIME_WARPED = 6,   // the walk time warped against the pose (7.3) inside the window
    BLENDED = 7,       // walk -> warp -> walk (7.4, the realtime method)
    JOG = 8,           // walk + run, time warped and blended 50/50
    LIVE = 9,          // the live layer: the pose and arms raised, engine weights, any time
};
inline constexpr int VIEWS = 9;
inline const char* view_name(int v) {
    static const char* names[] = {"", "walk", "sampled walk", "band-summed walk", "low-pass strand", "pose",
                                  "time-warped walk (7.3)", "blended warp (7.4)", "walk + run jog", "live layer"};
    return v >= 1 && v <= VIEWS ? names[v] : "?";
}

inline const char* pose_names[] = {"stoop", "crouch", "arms_raised", "sad", "enthusiastic"};

struct Scene {
    posewarp::Clip walk, run, pose, jog;
    posewarp::Skeleton skeleton;
    posewarp::Warping warp, warp73;
    posewarp::Warping warp_gained;  // warp whose pass band reads `gains`
    std::vector<float> gains;       // one per band of the warp's window: band 2 lifted
    bool gains_on = true;
    int band = 3;
    // the live layer: the pose and arms raised (the second pose), each with
    // its weight; arms raised masked to the upper body when `upper_body`
    posewarp::Clip arms;
    posewarp::LiveWalk live;
    posewarp::Layer layer_euler, layer_quat;
    float live_weights[2] = {1.0f, 0.6f};
    bool upper_body = true, quaternion_form = false;
    // the feet pass after the live layer (F): planted feet stay put
    posewarp::Feet feet;
    bool feet_on = true;
    std::vector<float> mask;
    float jog_weight = 0.5f;
    std::string pose_name;

    /// Builds everything for `pose`; returns an empty string or what failed.
    std::string build(const std::string& pose_name_in) {
        pose_name = pose_name_in;
        auto w = posewarp::Clip::builtin("walk");
        auto r = posewarp::Clip::builtin("run");
        auto p = posewarp::Clip::builtin(pose_name.c_str());
        auto s = posewarp::Skeleton::builtin();
        if (!w || !r || !p || !s) return "built-in data: " + (p ? posewarp::last_error() : p.status().message);
        walk = std::move(w.value());
        run = std::move(r.value());
        pose = std::move(p.value());
        skeleton = std::move(s.value());
        auto wp = posewarp::Warping::create(walk, pose);
        if (!wp) return wp.status().message;
        warp = std::move(wp.value());
        pw_warp_config cfg = pw_warp_config_default();
        cfg.method = PW_METHOD_TIMEWARP_SHIFT;
        auto w73 = posewarp::Warping::create(walk, pose, &cfg);
        if (!w73) return w73.status().message;
        warp73 = std::move(w73.value());
        auto bands = warp.band_count();
        if (!bands) return bands.status().message;
        gains.assign(bands.value(), 1.0f);
        if (gains.size() > 2) gains[2] = 1.5f;
        auto wg = warp.with_band_gains(gains);
        if (!wg) return wg.status().message;
        warp_gained = std::move(wg.value());
        if (std::string e = build_live(); !e.empty()) return e;
        return rebuild_jog();
    }

    /// The live layer in both forms, and the upper-body mask from the skeleton.
    std::string build_live() {
        auto a = posewarp::Clip::builtin("arms_raised");
        auto lw = posewarp::LiveWalk::create(walk);
        if (!a || !lw) return "live layer: " + posewarp::last_error();
        arms = std::move(a.value());
        live = std::move(lw.value());
        auto le = posewarp::Layer::create(live, {&pose, &arms});
        pw_layer_config qc = posewarp::default_layer_config();
        qc.form = PW_FORM_QUATERNION;
        auto lq = posewarp::Layer::create(live, {&pose, &arms}, &qc);
        if (!le) return le.status().message;
        if (!lq) return lq.status().message;
        layer_euler = std::move(le.value());
        auto ft = posewarp::Feet::create(skeleton, walk);
        if (!ft) return ft.status().message;
        feet = std::move(ft.value());
        layer_quat = std::move(lq.value());
        // pose 0 on every bone; pose 1 on the spine and above: the bones whose
        // chain to the root passes through "chest" (or the spine's first bone)
        size_t n = skeleton.bone_count().value();
        mask.assign(2 * n, 1.0f);
        auto chest = skeleton.find("chest");
        for (size_t b = 0; b < n; ++b) {
            bool upper = false;
            for (int j = int(b); j >= 0 && chest; j = skeleton.parent(size_t(j)).value())
                if (size_t(j) == chest.value()) upper = true;
            mask[n + b] = upper ? 1.0f : 0.0f;
        }
        return {};
    }

    /// The walk + run jog at `jog_weight` (0 the run, 1 the walk), four cycles of each aligned.
    std::string rebuild_jog() {
        pw_sample_window wa{2.0f, 6.4f, 15.0f}, wb{2.0f, 4.8f, 15.0f};
        pw_clip* j = nullptr;
        if (pw_clip_blend_timewarped(walk.get(), &wa, run.get(), &wb, jog_weight, nullptr, &j) != PW_OK)
            return posewarp::last_error();
        jog = posewarp::Clip(j);
        return {};
    }

    /// Local rotations and the root position of `view` at `t`.
    posewarp::Status motion(int view, float t, std::vector<pw_quat>& rot, pw_vec3& root) const {
        using posewarp::Status;
        auto bones = skeleton.bone_count();
        if (!bones) return bones.status();
        size_t n = bones.value();
        rot.assign(n, pw_quat{0, 0, 0, 1});
        Status s;
        switch (view) {
            case WALK: s = walk.rotations(t, rot); break;
            case SAMPLED: s = warp.rotations(PW_SOURCE_SAMPLED, t, rot); break;
            case PASS_BAND: s = (gains_on ? warp_gained : warp).rotations(PW_SOURCE_PASS_BAND, t, rot); break;
            case LOW_PASS:
                for (size_t b = 0; b < n && s.ok(); ++b) {
                    auto q = warp.low_pass_rotation(b, band, t);
                    s = q.status();
                    if (q) rot[b] = q.value();
                }
                break;
            case POSE: s = pose.rotations(0.0f, rot); break;
            case TIME_WARPED: {
                auto c = warp73.config();
                if (!c) return c.status();
                bool inside = t >= c.value().window.start && t <= c.value().window.end;
                s = inside ? warp73.rotations(PW_SOURCE_WARPED, t, rot) : walk.rotations(t, rot);
                break;
            }
            case BLENDED: s = warp.rotations(PW_SOURCE_BLENDED, t, rot); break;
            case JOG: s = jog.rotations(t, rot); break;
            case LIVE: {
                const posewarp::Layer& l = quaternion_form ? layer_quat : layer_euler;
                s = l.evaluate(t, {live_weights[0], live_weights[1]}, upper_body ? mask : std::vector<float>{},
                               rot.data(), rot.size());
                if (!s) return s;
                auto p = walk.position(0, t);
                if (!p) return p.status();
                root = p.value();
                if (!feet_on) return Status{};
                return feet.apply(t, std::min(1.0f, std::max(0.0f, live_weights[0])), rot, root);
            }
            default: return Status{PW_INVALID_ARGUMENT, "unknown view"};
        }
        if (!s) return s;
        const posewarp::Clip& rootClip = view == JOG ? jog : view == POSE ? pose : walk;
        auto p = rootClip.position(0, t);
        if (p) root = p.value();
        return p.status();
    }

    /// Joint positions in model space of `view` at `t`.
    posewarp::Status joints(int view, float t, std::vector<pw_vec3>& out) const {
        std::vector<pw_quat> rot;
        pw_vec3 root{0, 0, 0};
        auto s = motion(view, t, rot, root);
        if (!s) return s;
        return skeleton.joint_positions(rot, &root, out);
    }
};

}  // namespace demo
