// The demo's scene: the walk and pose it shows (the built-ins, or the user's
// BVH or glTF files, bones matched by name), which motion each view shows,
// and the joints it draws. Shared by the demo and its checker, so both
// compute joints the same way.
#pragma once
#include "posewarp.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace demo {

/// The seven views of the thesis's Example1, the jog and the live layer.
enum View {
    WALK = 1,          // the keyframed walk
    SAMPLED = 2,       // the walk as sampled at 15 Hz (getRotation)
    PASS_BAND = 3,     // the band-summed walk, gains adjustable
    LOW_PASS = 4,      // one low-pass strand (band selectable)
    POSE = 5,          // the pose
    TIME_WARPED = 6,   // the walk time warped against the pose (7.3) inside the window
    BLENDED = 7,       // walk -> warp -> walk (7.4, the realtime method)
    JOG = 8,           // walk + run, time warped and blended 50/50 (built-in walk)
    LIVE = 9,          // the live layer: the pose and a second pose, engine weights, any time
    GAIT = 10,         // walk and run blended live by speed, the live layer on top, the feet planted (key 0)
};
inline constexpr int VIEWS = 10;
inline const char* view_name(int v) {
    static const char* names[] = {"",
                                  "walk",
                                  "sampled walk",
                                  "band-summed walk",
                                  "low-pass strand",
                                  "pose",
                                  "time-warped walk (7.3)",
                                  "blended warp (7.4)",
                                  "walk + run jog",
                                  "live layer",
                                  "gait by speed"};
    return v >= 1 && v <= VIEWS ? names[v] : "?";
}

inline const char* pose_names[] = {"stoop", "crouch", "arms_raised", "sad", "enthusiastic"};

/// The engine's ground under the live layer (T): the walk's own floor, a
/// ramp of 12 degrees up the walk's way, or stairs (rise 8 % and tread 17 %
/// of the figure's height: 15 cm by 30 cm on the stick-man).
enum Terrain { FLAT = 0, RAMP = 1, STAIRS = 2 };
inline constexpr int TERRAINS = 3;
inline const char* terrain_name(int t) {
    static const char* names[] = {"flat", "ramp", "stairs"};
    return t >= 0 && t < TERRAINS ? names[t] : "?";
}

inline bool exists(const std::string& p) {
    struct stat st;
    return stat(p.c_str(), &st) == 0;
}

/// A file the user named: as given, or among Debian's assimp-testmodels
/// captures (so `--walk 01_01.bvh` finds the CMU file).
inline std::string resolve(const std::string& p) {
    if (exists(p) || p.empty() || p[0] == '/') return p;
    for (const char* dir : {"/usr/share/assimp/models/BVH/", "/usr/share/assimp/models/glTF2/"})
        if (exists(dir + p)) return dir + p;
    return p;
}

inline std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// A bone's name without a `prefix:`, in lower case (how names are matched second).
inline std::string plain(const std::string& s) {
    size_t k = s.rfind(':');
    return lower(k == std::string::npos ? s : s.substr(k + 1));
}

/// Whether a bone is on the figure's left, by its name: "left", a "_l" or
/// ".l" suffix, or an "L" before a capital ("LHipJoint", "LThumb").
inline bool left_side(const std::string& name) {
    size_t k = name.rfind(':');
    std::string raw = k == std::string::npos ? name : name.substr(k + 1);
    std::string n = lower(raw);
    if (n.find("left") != std::string::npos) return true;
    if (n.size() > 2 && (n.compare(n.size() - 2, 2, "_l") == 0 || n.compare(n.size() - 2, 2, ".l") == 0)) return true;
    return raw.size() > 1 && raw[0] == 'L' && std::isupper(static_cast<unsigned char>(raw[1]));
}

struct Scene {
    posewarp::Clip walk, run, pose, pose2, jog;
    posewarp::Skeleton skeleton;
    posewarp::Warping warp, warp73;
    posewarp::Warping warp_gained;  // warp whose pass band reads `gains`
    std::vector<float> gains;       // one per band of the warp's window: band 2 lifted
    bool gains_on = true;
    int band = 3;
    bool builtin = true;            // the built-in stick-man (then the jog and arms raised exist)
    // the live layer: the pose and a second pose (arms raised on the
    // stick-man; the pose again on other skeletons), each with its weight;
    // the second masked to the upper body when `upper_body`
    posewarp::LiveWalk live;
    posewarp::Layer layer_euler, layer_quat;
    float live_weights[2] = {1.0f, 0.6f};
    bool upper_body = true, quaternion_form = false;
    // the feet pass after the live layer (F): planted feet stay put
    // the feet of the live layer, one per form and mask the layer is
    // evaluated with (the footing sees the poses as the pass gets them):
    // [quaternion_form][upper_body], each built the first time it is used
    // (M and Q switch; a footing costs tens of milliseconds on a capture)
    mutable posewarp::Feet feet_for[2][2];
    mutable bool feet_built[2][2] = {};
    pw_feet_config feet_config{};
    mutable posewarp::FeetContext feet_context;  // the pass's buffers (the render thread's; rotations() is const)
    bool has_feet = false, feet_on = true;
    std::vector<pw_leg> legs;
    std::vector<std::vector<pw_contact>> contacts;
    pw_vec3 root_velocity{0, 0, 0};
    std::vector<float> mask;  // poses x bones: the pose's matched bones, the second's upper body
    float jog_weight = 0.5f;
    std::string walk_name, pose_name, second_name;
    std::vector<std::string> unmatched;  // bones of the walk the pose lacks
    // the figure's size and the ground under it, from the walk
    float height = 1.8f, ground = 0.0f;
    int terrain = FLAT;
    bool terrain_ignored = false;  // the checker's own test: the pass on the flat floor under a drawn terrain
    pw_vec3 forward{0, 0, 1};      // the walk's way on the floor (unit)
    size_t panel_bone = 0;
    // the gait (view 10, built-in only): the walk and run blended live by
    // speed, the live layer's poses on top at its weights, the feet pass
    // after the blend; the speed is piecewise constant in time (from, speed),
    // set by the Up and Down keys or, headless, three speeds over the span
    posewarp::Gait gait;
    mutable posewarp::GaitContext gait_context;
    bool has_gait = false;
    bool gait_locks_dropped = false;  // the checker's own test: the locks not carried, so nothing stays planted
    std::vector<std::pair<float, float>> gait_speeds;
    float gait_walk_speed = 0.0f, gait_run_speed = 0.0f;

    /// One frame of the gait view: the character stepped from time 0 at 60
    /// Hz through the speed schedule up to `t` (a function of `t` and the
    /// schedule alone, so the checker sees what the demo drew); the last
    /// frame's rotations, planted root, weights, and each leg's contact
    /// weight; `travelled` the ground covered.
    struct GaitFrame {
        float phase = 0, speed = 0, scale = 1, travelled = 0;
        float weights[2] = {0, 0};
        std::vector<float> contact;
    };
    float gait_speed_at(float t) const {
        float v = gait_speeds.empty() ? gait_walk_speed : gait_speeds[0].second;
        for (const auto& k : gait_speeds)
            if (k.first <= t) v = k.second;
        return v;
    }
    /// `each`, when given, is called after every step with its time, the
    /// frame so far (weights, phase, travelled, contacts), rotations and root.
    using GaitStep = std::function<void(float, const GaitFrame&, const std::vector<pw_quat>&, const pw_vec3&)>;
    posewarp::Status gait_motion(float t, std::vector<pw_quat>& rot, pw_vec3& root, GaitFrame* info = nullptr,
                                 const GaitStep* each = nullptr) const {
        using posewarp::Status;
        if (!has_gait) return Status{PW_INVALID_ARGUMENT, "no gait on this skeleton"};
        const float dt = 1.0f / 60.0f;
        int steps = int(std::floor(std::max(0.0f, t) * 60.0f));
        pw_gait_locks locks{};
        float phase = 0.0f, next = 0.0f, travelled = 0.0f, w[2] = {0, 0};
        pw_gait_job job{};
        job.gait = gait.get();
        job.context = gait_context.get();
        job.ahead = forward;
        job.style = layer_euler.get();
        job.style_weights = live_weights;
        job.style_weight_count = 2;
        job.out = rot.data();
        job.out_count = rot.size();
        job.root = &root;
        job.next_phase = &next;
        job.weights = w;
        job.weight_count = 2;
        job.locks = has_feet && feet_on ? &locks : nullptr;
        GaitFrame step_info;
        for (int k = 0; k <= steps; ++k) {
            job.phase = phase;
            job.speed = gait_speed_at(float(k) * dt);
            job.dt = k < steps ? dt : 0.0f;
            if (gait_locks_dropped) locks = pw_gait_locks{};
            if (Status s = posewarp::run_job(job); !s) return s;
            if (each) {
                describe(step_info, phase, job.speed, travelled, w);
                (*each)(float(k) * dt, step_info, rot, root);
            }
            if (k < steps) {
                travelled += job.speed * dt;
                phase = next;
            }
        }
        if (info) describe(*info, phase, job.speed, travelled, w);
        return Status{};
    }
    /// The gait frame's figures at `phase` under the blend's weights `w`.
    void describe(GaitFrame& info, float phase, float speed, float travelled, const float* w) const {
        info.phase = phase;
        info.speed = speed;
        info.travelled = travelled;
        info.weights[0] = w[0];
        info.weights[1] = w[1];
        // the stride is warped by what the game's speed asks beyond the blend's own
        auto own = gait.speed({w[0], w[1]});
        info.scale = own && own.value() > 0 ? std::clamp(speed / own.value(), 0.5f, 2.0f) : 1.0f;
        info.contact.assign(legs.size(), 0.0f);
        for (size_t l = 0; l < legs.size(); ++l) {
            auto c = gait.contact(l, phase, {w[0], w[1]});
            if (c) info.contact[l] = c.value();
        }
    }

    /// Builds everything: `walk_spec` empty for the built-in walk, else a
    /// BVH or glTF file (FILE#ANIM for a glTF animation); `pose_spec` a
    /// built-in pose name or FILE[@SECONDS|#FRAME]. Returns "" or what failed.
    std::string build(const std::string& walk_spec, const std::string& pose_spec) {
        builtin = walk_spec.empty() || walk_spec == "builtin:walk";
        if (std::string e = load_walk(walk_spec); !e.empty()) return e;
        if (std::string e = load_pose(pose_spec); !e.empty()) return e;
        pw_warp_config cfg = window_config();
        auto wp = posewarp::Warping::create(walk, pose, &cfg);
        if (!wp) return "warp: " + wp.status().message;
        warp = std::move(wp.value());
        pw_warp_config c73 = cfg;
        c73.method = PW_METHOD_TIMEWARP_SHIFT;
        auto w73 = posewarp::Warping::create(walk, pose, &c73);
        if (!w73) return "time warp: " + w73.status().message;
        warp73 = std::move(w73.value());
        auto bands = warp.band_count();
        if (!bands) return bands.status().message;
        gains.assign(bands.value(), 1.0f);
        if (gains.size() > 2) gains[2] = 1.5f;
        auto wg = warp.with_band_gains(gains);
        if (!wg) return wg.status().message;
        warp_gained = std::move(wg.value());
        if (std::string e = build_live(); !e.empty()) return e;
        measure();
        return rebuild_jog();
    }

    /// The same for the old command line: a built-in pose on the built-in walk.
    std::string build(const std::string& pose_name_in) { return build("", pose_name_in); }

    /// The warp's window: the original's 2.0 .. 6.0 s where the walk is long
    /// enough or loops (the built-in), else the whole walk.
    pw_warp_config window_config() const {
        pw_warp_config c = pw_warp_config_default();
        float d = walk.duration().value();
        if (!builtin && d < 6.0f) {
            c.window = pw_sample_window{0.0f, d, 15.0f};
            c.schedule = pw_schedule{0.0f, 0.3f * d, 0.7f * d, d};
        }
        return c;
    }

    std::string load_walk(const std::string& spec) {
        auto s = posewarp::Skeleton::builtin();
        auto r = posewarp::Clip::builtin("run");
        if (!s || !r) return "built-in data: " + posewarp::last_error();
        run = std::move(r.value());
        if (builtin) {
            auto w = posewarp::Clip::builtin("walk");
            if (!w) return w.status().message;
            walk = std::move(w.value());
            skeleton = std::move(s.value());
            walk_name = "built-in walk";
            return {};
        }
        auto l = load_file(spec);
        if (!l) return "--walk " + spec + ": " + l.status().message;
        skeleton = std::move(l.value().skeleton);
        walk = std::move(l.value().clip);
        walk_name = spec.substr(spec.rfind('/') + 1);
        return {};
    }

    static posewarp::Result<posewarp::Loaded> load_file(const std::string& spec) {
        std::string path = spec, anim;
        size_t hash = spec.rfind('#');
        std::string ext = lower(spec.substr(spec.rfind('.') + 1));
        if (hash != std::string::npos && (lower(spec).find(".gltf#") != std::string::npos ||
                                          lower(spec).find(".glb#") != std::string::npos)) {
            path = spec.substr(0, hash);
            anim = spec.substr(hash + 1);
            ext = lower(path.substr(path.rfind('.') + 1));
        }
        path = resolve(path);
        if (ext == "gltf" || ext == "glb") return posewarp::gltf::load_file(path.c_str(), anim.empty() ? nullptr : anim.c_str());
        return posewarp::bvh::load_file(path.c_str());
    }

    /// The walk's mean rotation of `bone` over the window (hemisphere aligned):
    /// what a bone the pose lacks is shifted to, so it keeps (nearly) its motion.
    pw_quat mean_rotation(size_t bone) const {
        pw_warp_config c = window_config();
        double x = 0, y = 0, z = 0, w = 0;
        pw_quat first{0, 0, 0, 1};
        for (int k = 0;; ++k) {
            float t = c.window.start + float(k) / c.window.rate;
            if (t > c.window.end) break;
            pw_quat q = walk.rotation(bone, t).value();
            if (k == 0) first = q;
            double s = q.x * first.x + q.y * first.y + q.z * first.z + q.w * first.w < 0 ? -1.0 : 1.0;
            x += s * q.x, y += s * q.y, z += s * q.z, w += s * q.w;
        }
        double n = std::sqrt(x * x + y * y + z * z + w * w);
        return n > 0 ? pw_quat{float(x / n), float(y / n), float(z / n), float(w / n)} : first;
    }

    std::string load_pose(const std::string& spec) {
        size_t n = skeleton.bone_count().value();
        unmatched.clear();
        std::vector<float> matched(n, 1.0f);
        bool is_builtin = spec.find('.') == std::string::npos && spec.find('/') == std::string::npos;
        if (is_builtin) {
            if (!builtin) return "--pose " + spec + ": a built-in pose needs the built-in walk; give FILE@SECONDS";
            auto p = posewarp::Clip::builtin(spec.c_str());
            if (!p) return "--pose " + spec + ": " + p.status().message;
            pose = std::move(p.value());
            pose_name = spec;
        } else {
            std::string file = spec;
            float time = 0.0f;
            int frame = -1;
            if (size_t at = spec.rfind('@'); at != std::string::npos) {
                file = spec.substr(0, at);
                time = float(std::atof(spec.c_str() + at + 1));
            } else if (size_t h = spec.rfind('#'); h != std::string::npos && lower(spec).find(".bvh#") != std::string::npos) {
                file = spec.substr(0, h);
                frame = std::atoi(spec.c_str() + h + 1);
            }
            auto l = load_file(file);
            if (!l) return "--pose " + spec + ": " + l.status().message;
            const posewarp::Clip& c = l.value().clip;
            if (frame >= 0) {
                auto t0 = c.key_time(0, 0), t1 = c.key_time(0, 1);
                if (t0 && t1) time = float(frame) * (t1.value() - t0.value());
            }
            auto p = c.pose_at(time);
            if (!p) return "--pose " + spec + ": " + p.status().message;
            const posewarp::Skeleton& from = l.value().skeleton;
            std::vector<pw_quat> rot(n);
            size_t found = 0;
            for (size_t b = 0; b < n; ++b) {
                std::string name = skeleton.name(b).value();
                auto i = from.find(name.c_str());
                size_t k = i ? i.value() : size_t(-1);
                for (size_t j = 0; !i && j < from.bone_count().value(); ++j)
                    if (plain(from.name(j).value()) == plain(name)) k = j;
                if (k != size_t(-1)) {
                    rot[b] = p.value().rotation(k, 0.0f).value();
                    ++found;
                } else {
                    rot[b] = mean_rotation(b);
                    matched[b] = 0.0f;
                    unmatched.push_back(name);
                }
            }
            if (found == 0) return "--pose " + spec + ": no bone of the pose has a name of the walk's";
            auto pc = posewarp::Clip::pose(rot);
            if (!pc) return pc.status().message;
            pose = std::move(pc.value());
            pose_name = spec.substr(spec.rfind('/') + 1);
        }
        mask.assign(2 * n, 1.0f);
        std::copy(matched.begin(), matched.end(), mask.begin());
        return {};
    }

    /// The live layer in both forms, the masks, and the feet pass.
    std::string build_live() {
        size_t n = skeleton.bone_count().value();
        if (builtin) {
            auto a = posewarp::Clip::builtin("arms_raised");
            if (!a) return a.status().message;
            pose2 = std::move(a.value());
            second_name = "arms raised";
        } else {
            auto p = pose.pose_at(0.0f);
            if (!p) return p.status().message;
            pose2 = std::move(p.value());
            second_name = "pose (upper body)";
        }
        auto lw = posewarp::LiveWalk::create(walk);
        if (!lw) return "live layer: " + lw.status().message;
        live = std::move(lw.value());
        pw_layer_config ec = posewarp::default_layer_config();
        ec.window = window_config().window;
        pw_layer_config qc = ec;
        qc.form = PW_FORM_QUATERNION;
        auto le = posewarp::Layer::create(live, {&pose, &pose2}, &ec);
        auto lq = posewarp::Layer::create(live, {&pose, &pose2}, &qc);
        if (!le) return le.status().message;
        if (!lq) return lq.status().message;
        layer_euler = std::move(le.value());
        layer_quat = std::move(lq.value());
        // pose 1 on the spine and above: bones whose chain to the root passes
        // through the chest (or the first spine bone found by name)
        long chest = -1;
        for (const char* c : {"chest", "spine1", "spine", "chest1", "ab"})
            for (size_t b = 0; b < n && chest < 0; ++b)
                if (plain(skeleton.name(b).value()) == c) chest = long(b);
        for (size_t b = 0; b < n; ++b) {
            bool upper = false;
            for (long j = long(b); j >= 0 && chest >= 0; j = skeleton.parent(size_t(j)).value())
                if (j == chest) upper = true;
            mask[n + b] = upper ? mask[b] : 0.0f;
        }
        // the feet: legs by name, tolerances by leg length, the layer's footing
        has_feet = false;
        legs.clear();
        contacts.clear();
        pw_feet_config fc = pw_feet_config_default();
        auto probe = posewarp::Feet::create(skeleton, walk);
        if (probe && probe.value().legs(legs).ok() && !legs.empty()) {
            pw_vec3 k = skeleton.rest_offset(legs[0].knee).value(), a = skeleton.rest_offset(legs[0].ankle).value();
            float len = std::sqrt(k.x * k.x + k.y * k.y + k.z * k.z) + std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
            fc.height_tolerance *= len / 0.85f;
            fc.speed_tolerance *= len / 0.85f;
            feet_config = fc;
            for (auto& row : feet_built) row[0] = row[1] = false;
            if (live_feet(false, true).ok()) {  // (the default: Euler, upper-body mask)
                const posewarp::Feet& feet = feet_for[0][1];
                feet_context = posewarp::FeetContext::create(feet).value();
                has_feet = true;
                contacts.resize(legs.size());
                for (size_t l = 0; l < legs.size(); ++l)
                    if (!feet.contacts(l, contacts[l])) contacts[l].clear();  // no markers drawn for that leg
                root_velocity = feet.root_velocity().value();
            }
        }
        // the walk's way: against the world's motion under an in-place walk, else the root's travel
        {
            pw_vec3 d = root_velocity;
            if (d.x * d.x + d.z * d.z < 1e-12f) {
                auto a = walk.position(0, 0.0f), b = walk.position(0, walk.duration().value());
                if (a && b) d = pw_vec3{b.value().x - a.value().x, 0, b.value().z - a.value().z};
            }
            float len = std::sqrt(d.x * d.x + d.z * d.z);
            forward = len > 1e-6f ? pw_vec3{d.x / len, 0, d.z / len} : pw_vec3{0, 0, 1};
        }
        for (size_t b = 0; b < n; ++b) {
            std::string nm = plain(skeleton.name(b).value());
            if (nm == "thigh_l" || nm == "leftupleg" || nm == "lefthip" || nm == "leftthigh") panel_bone = b;
        }
        return {};
    }

    /// The figure's height and the ground under it, over the warp's span.
    void measure() {
        std::vector<pw_vec3> j;
        float lo = 1e30f, hi = -1e30f, ground_lo = 1e30f;
        float d = walk.duration().value();
        for (int k = 0; k < 24; ++k) {
            if (!joints(WALK, d * float(k) / 24.0f, j).ok()) continue;
            float flo = 1e30f, fhi = -1e30f;
            for (const pw_vec3& p : j) flo = std::min(flo, p.y), fhi = std::max(fhi, p.y);
            lo = std::min(lo, flo);
            hi = std::max(hi, fhi);
            ground_lo = std::min(ground_lo, flo);
        }
        if (hi > lo) height = hi - lo;
        if (ground_lo < 1e29f) ground = ground_lo;
    }

    /// The walk + run jog at `jog_weight` (0 the run, 1 the walk), four
    /// cycles of each aligned; the walk itself on other skeletons.
    std::string rebuild_jog() {
        if (!builtin) return {};  // no run for another skeleton: the JOG view shows the walk
        if (!has_gait) {
            const posewarp::Clip* cycles[] = {&walk, &run};
            auto g = posewarp::Gait::create(skeleton, cycles);
            if (!g) return "gait: " + g.status().message;
            gait = std::move(g.value());
            auto gc = posewarp::GaitContext::create(gait);
            if (!gc) return "gait: " + gc.status().message;
            gait_context = std::move(gc.value());
            std::vector<float> sp;
            if (auto st = gait.speeds(sp); !st || sp.size() != 2) return "gait: " + st.message;
            gait_walk_speed = sp[0];
            gait_run_speed = sp[1];
            has_gait = true;
        }
        pw_sample_window wa{2.0f, 6.4f, 15.0f}, wb{2.0f, 4.8f, 15.0f};
        pw_clip* j = nullptr;
        if (pw_clip_blend_timewarped(walk.get(), &wa, run.get(), &wb, jog_weight, nullptr, &j) != PW_OK)
            return posewarp::last_error();
        jog = posewarp::Clip(j);
        return {};
    }

    /// The terrain's height `along` the walk's way (world, the figure's
    /// units); and the height the character's origin stands at there (on
    /// the stairs their mean slope: an engine's controller does not jump a step).
    float terrain_height(float along) const {
        float k = height / 1.8f;
        switch (terrain) {
            case RAMP: return along * 0.2126f;  // tan 12 degrees
            case STAIRS: return 0.15f * k * std::floor(along / (0.3f * k));
            default: return 0.0f;
        }
    }
    float origin_height(float along) const { return terrain == STAIRS ? along * 0.5f : terrain_height(along); }
    /// How far along the walk's way a model-space point is at walk time `t`
    /// (an in-place walk's world moves under it at the root speed).
    float along(const pw_vec3& p, float t) const {
        return (p.x + root_velocity.x * t) * forward.x + (p.z + root_velocity.z * t) * forward.z;
    }
    /// The ground the engine gives the feet pass under model-space point
    /// `p` at `t`, the character's origin standing on the terrain under `root`.
    pw_ground ground_under(const pw_vec3& p, float t, const pw_vec3& root) const {
        float a = along(p, t);
        float h = terrain_height(a) - origin_height(along(root, t));
        float slope = terrain == RAMP ? 0.2126f : 0.0f;
        return pw_ground{h, {-slope * forward.x, 1.0f, -slope * forward.z}};
    }

    /// Whether leg `l` of the walk is planted at `t` (walk time, looped).
    bool planted(size_t l, float t) const {
        if (l >= contacts.size()) return false;
        float d = walk.duration().value();
        float p = d > 0 ? t - std::floor(t / d) * d : t;
        for (const pw_contact& c : contacts[l]) {
            bool in = c.start <= c.end ? (p >= c.start && p <= c.end) : (p >= c.start || p <= c.end);
            if (in) return true;
        }
        return false;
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
            case JOG: s = (builtin ? jog : walk).rotations(t, rot); break;
            case GAIT:
                if (!has_gait) {
                    s = walk.rotations(t, rot);
                    break;
                }
                return gait_motion(t, rot, root);
            case LIVE: {
                const posewarp::Layer& l = quaternion_form ? layer_quat : layer_euler;
                s = l.evaluate(t, {live_weights[0], live_weights[1]}, upper_body ? mask : full_mask(), rot.data(),
                               rot.size());
                if (!s) return s;
                auto p = walk.position(0, t);
                if (!p) return p.status();
                root = p.value();
                if (!has_feet || !feet_on) return Status{};
                if (Status b = live_feet(quaternion_form, upper_body); !b) return b;
                const posewarp::Feet& feet = feet_for[quaternion_form][upper_body];
                if (terrain == FLAT || terrain_ignored) return feet.apply(feet_context, t, {live_weights[0], live_weights[1]}, rot, root);
                // the engine's ground, looked up where the pass says the feet will be
                const pw_vec3 origin = root;
                auto lookup = [&](const pw_vec3* at, size_t count, pw_ground* out) noexcept {
                    for (size_t l = 0; l < count; ++l) out[l] = ground_under(at[l], t, origin);
                };
                return feet.apply_ground_lookup(feet_context, t, {live_weights[0], live_weights[1]}, lookup, rot,
                                                root);
            }
            default: return Status{PW_INVALID_ARGUMENT, "unknown view"};
        }
        if (!s) return s;
        // the pose stands where the walk's root is (a pose read off another
        // capture would stand where that one was)
        const posewarp::Clip& rootClip = view == JOG && builtin ? jog : walk;
        auto p = rootClip.position(0, t);
        if (p) root = p.value();
        return p.status();
    }

    /// Both poses on every bone the pose has (no upper-body mask).
    /// The live layer's feet for this form and mask, built on first use.
    posewarp::Status live_feet(bool quaternion, bool upper) const {
        if (feet_built[quaternion][upper]) return posewarp::Status{};
        auto ft = posewarp::Feet::for_layer_masked(skeleton, quaternion ? layer_quat : layer_euler,
                                                   upper ? mask : full_mask(), {}, &feet_config);
        if (!ft) return ft.status();
        feet_for[quaternion][upper] = std::move(ft.value());
        feet_built[quaternion][upper] = true;
        return posewarp::Status{};
    }
    std::vector<float> full_mask() const {
        std::vector<float> m = mask;
        size_t n = m.size() / 2;
        for (size_t b = 0; b < n; ++b) m[n + b] = m[b];
        return m;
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
