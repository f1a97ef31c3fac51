// The layer inside an engine's own animation graph (issue #27): an
// engine-style frame loop that samples its own walk and run clips, blends
// them by speed itself, puts the crouch on top as an additive layer by the
// walk's phase, plants the feet, and moves its character by root motion.
// GLM is the engine's math; posewarp is called only where its job is.
//
//   engine_graph [--frames N] [--check]
//
// With --check (ctest engine_graph) it also runs the frames where the
// engine's pose is the walk alone and checks them against the library's own
// evaluation of the same layer (pw_layer_evaluate plus the feet pass): they
// must agree within 1e-5 rad; it prints the largest difference and exits 1
// beyond it.
#include <posewarp.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

glm::quat toGlm(const pw_quat& q) { return glm::quat(q.w, q.x, q.y, q.z); }
pw_quat toPw(const glm::quat& q) { return pw_quat{q.x, q.y, q.z, q.w}; }

/// The engine's own blend: per bone, shortest-arc normalised LERP.
void blend(const std::vector<pw_quat>& a, const std::vector<pw_quat>& b, float w, std::vector<pw_quat>& out) {
    out.resize(a.size());
    for (size_t i = 0; i < a.size(); ++i) {
        glm::quat qa = toGlm(a[i]), qb = toGlm(b[i]);
        if (glm::dot(qa, qb) < 0.0f) qb = -qb;
        out[i] = toPw(glm::normalize(qa * (1.0f - w) + qb * w));
    }
}

/// The angle between two rotations (q and -q are one): 2 atan2(|a - s b|,
/// |a + s b|), s the sign of their dot (acos near 1 loses the small angles).
float angle(const pw_quat& a, const pw_quat& b) {
    glm::quat qa = toGlm(a), qb = toGlm(b);
    if (glm::dot(qa, qb) < 0.0f) qb = -qb;
    return 2.0f * std::atan2(glm::length(qa - qb), glm::length(qa + qb));
}

int fail(const char* what, const posewarp::Status& s) {
    std::fprintf(stderr, "engine_graph: %s: %s\n", what, s.message.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 240;
    bool check = false;
    for (int a = 1; a < argc; ++a) {
        std::string s = argv[a];
        if (s == "--frames" && a + 1 < argc) frames = std::atoi(argv[++a]);
        else if (s == "--check") check = true;
        else {
            std::fprintf(stderr, "usage: engine_graph [--frames N] [--check]\n");
            return 2;
        }
    }
    if (frames < 1 || frames > 100000) {
        std::fprintf(stderr, "engine_graph: --frames takes 1 to 100000\n");
        return 2;
    }
    // The engine's assets: a skeleton, its locomotion clips, a style pose.
    auto skel = posewarp::Skeleton::builtin();
    auto walk = posewarp::Clip::builtin("walk");
    auto run = posewarp::Clip::builtin("run");
    auto crouch = posewarp::Clip::builtin("crouch");
    if (!skel || !walk || !run || !crouch) return fail("the built-ins", walk.status());
    // Built once: the style layer on the walk, and the feet with its footing.
    auto live = posewarp::LiveWalk::create(walk.value());
    if (!live) return fail("live walk", live.status());
    auto layer = posewarp::Layer::create(live.value(), {&crouch.value()});
    if (!layer) return fail("layer", layer.status());
    auto feet = posewarp::Feet::for_layer(skel.value(), layer.value());
    if (!feet) return fail("feet", feet.status());
    auto ctx = posewarp::FeetContext::create(feet.value());
    if (!ctx) return fail("feet context", ctx.status());
    const size_t n = skel.value().bone_count().value();
    const float walkCycle = walk.value().duration().value(), runCycle = run.value().duration().value();
    std::vector<float> weights{1.0f};

    // The engine's per-frame buffers (its own, reused).
    std::vector<pw_quat> walkPose(n), runPose(n), pose(n), additive(n), reference(n);
    glm::vec3 position(0.0f);  // the character in the world
    float heading = 0.0f;
    float phase = 0.0f;  // the locomotion's phase, the walk's cycle as the clock
    float worst = 0.0f, rootWorst = 0.0f;
    int checked = 0;
    const float dt = 1.0f / 60.0f;
    for (int f = 0; f < frames; ++f) {
        // The engine's speed control: walk, then a blend toward the run, then back.
        float u = float(f) / float(frames);
        float toRun = check ? 0.0f : 0.5f - 0.5f * std::cos(u * 6.2831853f);
        // Its own sync: one phase for both clips, advanced at the blended cycle's rate.
        float cycle = walkCycle * (1.0f - toRun) + runCycle * toRun;
        phase += dt / cycle;
        phase -= std::floor(phase);
        // 1. The engine samples and blends its own clips.
        if (!walk.value().rotations(phase * walkCycle, walkPose)) return fail("walk", posewarp::Status{});
        if (!run.value().rotations(phase * runCycle, runPose)) return fail("run", posewarp::Status{});
        blend(walkPose, runPose, toRun, pose);
        // 2. The style on top, additively, by phase.
        auto s = layer.value().evaluate_additive_phase(phase, weights, {}, additive.data(), additive.size());
        if (!s) return fail("additive", s);
        if (!(s = posewarp::apply_additive(pose.data(), additive.data(), pose.size()))) return fail("apply", s);
        // 3. The feet, on the walk's timeline (phase x the walk's cycle).
        float walkTime = phase * walkCycle;
        pw_vec3 root = walk.value().position(0, walkTime).value();
        if (!(s = feet.value().apply(ctx.value(), walkTime, weights, pose, root))) return fail("feet", s);
        // 4. Root motion: the walk's, over this frame's share of its cycle, turned into the world.
        auto motion = feet.value().root_motion(walkTime, walkTime + dt * walkCycle / cycle);
        if (!motion) return fail("root motion", motion.status());
        glm::vec3 step(motion.value().translation.x, 0.0f, motion.value().translation.z);
        float c = std::cos(heading), sn = std::sin(heading);
        position += glm::vec3(c * step.x + sn * step.z, 0.0f, -sn * step.x + c * step.z);
        heading += motion.value().heading;
        // Where the engine's pose is the walk alone, the library's own evaluation is the same frame.
        if (check && toRun == 0.0f) {
            if (!(s = layer.value().evaluate_phase(phase, weights, {}, reference.data(), reference.size())))
                return fail("reference", s);
            pw_vec3 r2 = walk.value().position(0, walkTime).value();
            if (!(s = feet.value().apply(ctx.value(), walkTime, weights, reference, r2))) return fail("reference feet", s);
            for (size_t b = 0; b < n; ++b) worst = std::max(worst, angle(pose[b], reference[b]));
            rootWorst = std::max(rootWorst, std::fabs(root.y - r2.y));
            ++checked;
        }
    }
    std::printf("engine_graph: %d frames, the character %.2f m from its start, heading %.3f rad\n", frames,
                double(glm::length(position)), double(heading));
    if (check) {
        std::printf("engine_graph: %d frames against pw_layer_evaluate + the feet pass: at most %.3g rad apart, "
                    "roots %.3g m\n",
                    checked, double(worst), double(rootWorst));
        if (checked == 0 || !(worst <= 1e-5f) || !(rootWorst <= 1e-5f)) return 1;
    }
    return 0;
}
