// A crowd as an engine runs one (issue #29): N characters of one walk, each
// with its own clock and pace, its own weights of two styles (the crouch and
// arms raised), its own held foot locks, some of them on a terrain of steps.
// Per frame: the layer for every character in one call
// (Layer::evaluate_batch), then the feet for every character in one call
// (Feet::apply_batch), the crowd split between threads, each with its own
// FeetContext (the layer and the feet are shared, read only).
//
//   crowd [--characters N] [--frames F] [--threads T] [--check]
//
// With --check (ctest crowd) every character of every frame is also run
// through the single calls (pw_layer_evaluate, then pw_feet_apply_held, or
// pw_feet_apply_ground for the characters on the terrain) from the same
// inputs: the crowd's rotations and roots must be those bit for bit; it
// prints how many it compared and exits 1 on the first difference.
#include <posewarp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

constexpr size_t kBones = 21, kLegs = 2, kPoses = 2;

/// What the crowd is made of, per character, and its per-frame buffers.
struct Crowd {
    std::vector<float> start, pace;  // each one's clock: start + pace * game time
    std::vector<float> times, weights;
    std::vector<pw_quat> rotations;  // characters x bones
    std::vector<pw_vec3> roots;
    std::vector<pw_foot_locks> locks;
    std::vector<pw_ground> ground;  // characters x legs
    std::vector<bool> on_steps;
};

/// The terrain under a point `along` the way: steps 6 cm high, 40 cm deep.
float steps(float along) { return 0.06f * std::floor(along / 0.4f); }

bool same(const void* a, const void* b, size_t bytes) { return std::memcmp(a, b, bytes) == 0; }

/// Two pw_foot_locks field by field (the struct has padding after `contact`).
bool same_locks(const pw_foot_locks& a, const pw_foot_locks& b) {
    return a.held == b.held && same(a.contact, b.contact, sizeof a.contact) && same(a.lap, b.lap, sizeof a.lap) &&
           same(a.offset, b.offset, sizeof a.offset) && same(a.turns, b.turns, sizeof a.turns) &&
           same(a.extra, b.extra, sizeof a.extra);
}

}  // namespace

int main(int argc, char** argv) {
    size_t n = 2000, frames = 60, threads = 2;
    bool check = false;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&]() -> long { return i + 1 < argc ? std::atol(argv[++i]) : -1; };
        if (a == "--characters") n = static_cast<size_t>(std::max(1L, next()));
        else if (a == "--frames") frames = static_cast<size_t>(std::max(1L, next()));
        else if (a == "--threads") threads = static_cast<size_t>(std::clamp(next(), 1L, 64L));
        else if (a == "--check") check = true;
        else {
            std::fprintf(stderr, "usage: crowd [--characters N] [--frames F] [--threads T] [--check]\n");
            return 2;
        }
    }
    auto fail = [](const char* what, const posewarp::Status& s) {
        std::fprintf(stderr, "crowd: %s: %s (%s)\n", what, s.message.c_str(), s.name());
        return 1;
    };
    auto skel = posewarp::Skeleton::builtin();
    auto walk = posewarp::Clip::builtin("walk");
    auto crouch = posewarp::Clip::builtin("crouch");
    auto arms = posewarp::Clip::builtin("arms_raised");
    if (!skel || !walk || !crouch || !arms) return fail("built-in clips", walk.status());
    auto live = posewarp::LiveWalk::create(walk.value());
    if (!live) return fail("live walk", live.status());
    auto layer = posewarp::Layer::create(live.value(), {&crouch.value(), &arms.value()});
    if (!layer) return fail("layer", layer.status());
    // (the deltas laid out for the batch now, so no frame allocates)
    if (auto s = layer.value().prepare_batch(); !s) return fail("prepare_batch", s);
    auto feet = posewarp::Feet::for_layer(skel.value(), layer.value());
    if (!feet) return fail("feet", feet.status());
    std::vector<posewarp::FeetContext> contexts;
    for (size_t t = 0; t < threads; ++t) {
        auto c = posewarp::FeetContext::create(feet.value());
        if (!c) return fail("feet context", c.status());
        contexts.push_back(std::move(c.value()));
    }
    auto velocity = feet.value().root_velocity();
    if (!velocity) return fail("root velocity", velocity.status());
    const float walk_length = walk.value().duration().value();

    Crowd crowd;
    uint64_t seed = 0x2545f4914f6cdd1dULL;
    auto unit = [&]() {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        return static_cast<float>(seed >> 40) / static_cast<float>(1ULL << 24);
    };
    // the last quarter of the crowd stands on the terrain: the feet batch
    // takes one ground for all of its characters or none, so they are
    // contiguous and each thread runs its share of either part in one call
    const size_t on_flat = n - n / 4;
    for (size_t c = 0; c < n; ++c) {
        crowd.start.push_back(unit() * 60.0f);
        crowd.pace.push_back(0.8f + 0.4f * unit());
        crowd.on_steps.push_back(c >= on_flat);
    }
    crowd.times.resize(n);
    crowd.weights.resize(n * kPoses);
    crowd.rotations.resize(n * kBones);
    crowd.roots.resize(n);
    crowd.locks.assign(n, pw_foot_locks{});
    crowd.ground.assign(n * kLegs, pw_ground{0.0f, {0.0f, 1.0f, 0.0f}});
    // (the check's copies of the feet's inputs, made once)
    std::vector<pw_quat> input(n * kBones), single(kBones);
    std::vector<pw_vec3> input_roots(n);
    std::vector<pw_foot_locks> input_locks(n);
    std::vector<posewarp::Status> status(threads);

    size_t compared = 0;
    double layer_ms = 0.0, feet_ms = 0.0;
    for (size_t f = 0; f < frames; ++f) {
        const float game = static_cast<float>(f) / 60.0f;
        for (size_t c = 0; c < n; ++c) {
            float t = crowd.start[c] + crowd.pace[c] * game;
            crowd.times[c] = t;
            // the styles fading in and out at each one's own rate
            crowd.weights[c * kPoses] = 0.5f + 0.5f * std::sin(0.7f * t + static_cast<float>(c));
            crowd.weights[c * kPoses + 1] = 0.3f + 0.3f * std::cos(0.4f * t + static_cast<float>(c));
            float loop = t - std::floor(t / walk_length) * walk_length;
            crowd.roots[c] = walk.value().position(0, loop).value();
        }
        // the ground under each stepped character's feet, where its walk has them
        for (size_t c = on_flat; c < n; ++c) {
            for (size_t l = 0; l < kLegs; ++l) {
                float along = velocity.value().z * crowd.times[c];
                crowd.ground[c * kLegs + l].height = steps(along + 0.3f * static_cast<float>(l)) - steps(along);
            }
        }
        auto began = std::chrono::steady_clock::now();
        if (auto s = layer.value().evaluate_batch(crowd.times, crowd.weights, {}, crowd.rotations.data(),
                                                  crowd.rotations.size(), kBones);
            !s)
            return fail("evaluate_batch", s);
        auto layered = std::chrono::steady_clock::now();
        layer_ms += std::chrono::duration<double, std::milli>(layered - began).count();
        if (check) {
            input = crowd.rotations;
            input_roots = crowd.roots;
            input_locks = crowd.locks;
        }
        // each thread runs the feet of its share of each part in one call
        auto run = [&](size_t k, size_t from, size_t to, bool ground) {
            size_t per = (to - from + threads - 1) / threads, first = std::min(to, from + k * per);
            size_t count = std::min(per, to - first);
            if (!count) return posewarp::Status{};
            posewarp::Span<float> t(&crowd.times[first], count), w(&crowd.weights[first * kPoses], count * kPoses);
            posewarp::Span<pw_ground> g;
            if (ground) g = posewarp::Span<pw_ground>(&crowd.ground[first * kLegs], count * kLegs);
            return feet.value().apply_batch(contexts[k], t, w, ground ? nullptr : &crowd.locks[first],
                                            &crowd.rotations[first * kBones], count * kBones, kBones,
                                            &crowd.roots[first], nullptr, 0, nullptr, g);
        };
        std::vector<std::thread> pool;
        for (size_t k = 0; k < threads; ++k) {
            pool.emplace_back([&, k] {
                status[k] = run(k, 0, on_flat, false);
                if (status[k]) status[k] = run(k, on_flat, n, true);
            });
        }
        for (auto& t : pool) t.join();
        for (const auto& s : status)
            if (!s) return fail("apply_batch", s);
        auto done = std::chrono::steady_clock::now();
        feet_ms += std::chrono::duration<double, std::milli>(done - layered).count();
        if (!check) continue;
        // each character again through the single calls, from the same inputs
        for (size_t c = 0; c < n; ++c) {
            posewarp::Span<float> w(&crowd.weights[c * kPoses], kPoses);
            if (auto s = layer.value().evaluate(crowd.times[c], w, {}, single.data(), single.size()); !s)
                return fail("evaluate", s);
            if (!same(single.data(), &input[c * kBones], kBones * sizeof(pw_quat))) {
                std::fprintf(stderr, "crowd: frame %zu, character %zu: the layer's batch is not its evaluate\n", f, c);
                return 1;
            }
            pw_vec3 root = input_roots[c];
            pw_foot_locks locks = input_locks[c];
            posewarp::Status s =
                crowd.on_steps[c]
                    ? feet.value().apply_ground(contexts[0], crowd.times[c], w,
                                                posewarp::Span<pw_ground>(&crowd.ground[c * kLegs], kLegs), single, root)
                    : feet.value().apply_held(contexts[0], locks, crowd.times[c], w, single, root);
            if (!s) return fail("the single feet call", s);
            if (!same(single.data(), &crowd.rotations[c * kBones], kBones * sizeof(pw_quat)) ||
                !same(&root, &crowd.roots[c], sizeof root) || (!crowd.on_steps[c] && !same_locks(locks, crowd.locks[c]))) {
                std::fprintf(stderr, "crowd: frame %zu, character %zu: the feet batch is not its single call\n", f, c);
                return 1;
            }
            ++compared;
        }
    }
    std::printf("crowd: %zu characters, %zu frames, %zu threads: %.3f ms a frame for the layer's batch, %.3f ms for "
                "the feet batches (one run, this machine; not a benchmark)\n",
                n, frames, threads, layer_ms / static_cast<double>(frames), feet_ms / static_cast<double>(frames));
    if (check) std::printf("crowd: %zu character-frames equal their single calls bit for bit\n", compared);
    return 0;
}
