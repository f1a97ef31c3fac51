// Every wrapper of posewarp.hpp on a good call and on a bad one (the bad
// one's status and message reach the caller; nothing is swallowed). Built
// with and without exceptions, like the rest of cpp_hpp.
#include "posewarp.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {
int fails = 0;
#define EXPECT(x)                                                                \
    do {                                                                         \
        if (!(x)) {                                                              \
            ++fails;                                                             \
            std::fprintf(stderr, "%s:%d: EXPECT failed: %s\n", __FILE__, __LINE__, #x); \
        }                                                                        \
    } while (0)

template <class R>
bool fails_with(const R& r, pw_status code) {
    return !r.ok() && r.status().code == code && !r.status().message.empty();
}
bool fails_with(const posewarp::Status& s, pw_status code) { return !s.ok() && s.code == code && !s.message.empty(); }
}  // namespace

using namespace posewarp;

int every_wrapper_checks() {
    EXPECT(std::string(version()).find('.') != std::string::npos);
    EXPECT(std::string(status_name(PW_BUFFER_TOO_SMALL)) == "PW_BUFFER_TOO_SMALL");
    EXPECT(default_config().window.rate == 15.0f && default_window().end == 6.0f);
    EXPECT(default_timewarp_params().bend_weight == 5.0f);
    auto e = euler_from_quat(pw_quat{0, 0.3826834f, 0, 0.9238795f});  // 45 degrees heading
    EXPECT(e.ok() && std::fabs(e.value().heading - 0.7853982f) < 1e-6f);
    auto q = quat_from_euler(e.value());
    EXPECT(q.ok() && std::fabs(q.value().y - 0.3826834f) < 1e-6f);
    EXPECT(fails_with(euler_from_quat(pw_quat{0, 0, 0, 0}), PW_ZERO_QUATERNION));
    EXPECT(fails_with(quat_from_euler(pw_euler{NAN, 0, 0}), PW_NON_FINITE));

    Clip walk = Clip::builtin("walk").value();
    Clip pose = Clip::builtin("stoop").value();
    EXPECT(walk.duration().ok() && walk.duration().value() > 0.5f);
    EXPECT(walk.rotation(3, 1.0f).ok() && fails_with(walk.rotation(99, 1.0f), PW_INDEX_OUT_OF_RANGE));
    EXPECT(walk.position(0, 1.0f).ok() && fails_with(walk.position(0, NAN), PW_NON_FINITE));
    EXPECT(walk.has_positions(0).ok() && fails_with(walk.has_positions(99), PW_INDEX_OUT_OF_RANGE));
    EXPECT(walk.key_count(0).value() > 1 && walk.key_time(0, 1).value() > 0.0f);
    EXPECT(fails_with(walk.key_time(0, 100000), PW_INDEX_OUT_OF_RANGE));
    EXPECT(walk.pose_at(0.5f).ok() && fails_with(walk.pose_at(NAN), PW_NON_FINITE));
    EXPECT(walk.range(0.0f, 0.5f).ok() && fails_with(walk.range(0.5f, 0.1f), PW_INVALID_WINDOW));
    EXPECT(walk.equalise({1, 1, 1, 1, 1}).ok() && fails_with(walk.equalise({1, 1}), PW_GAIN_COUNT_MISMATCH));
    std::vector<pw_quat> rest(21, pw_quat{0, 0, 0, 1});
    EXPECT(Clip::pose(rest).ok() && fails_with(Clip::pose({}), PW_NO_BONES));
    EXPECT(fails_with(Clip::from_tracks({}), PW_NO_BONES));
    Clip run = Clip::builtin("run").value();
    pw_sample_window wa{2.0f, 6.4f, 15.0f}, wb{2.0f, 4.8f, 15.0f};
    EXPECT(Clip::blend_timewarped(walk, wa, run, wb, 0.5f).ok());
    EXPECT(fails_with(Clip::blend_timewarped(walk, wa, run, wb, 2.0f), PW_INVALID_WEIGHT));

    Skeleton skel = Skeleton::builtin().value();
    EXPECT(skel.bone_count().value() == 21 && skel.find("calf_l").value() == 14);
    EXPECT(fails_with(skel.find("tail"), PW_UNKNOWN_NAME));
    EXPECT(skel.rest_offset(14).ok() && fails_with(skel.rest_offset(99), PW_INDEX_OUT_OF_RANGE));
    EXPECT(fails_with(skel.parent(99), PW_INDEX_OUT_OF_RANGE));
    std::vector<pw_vec3> joints;
    EXPECT(fails_with(skel.joint_positions({}, nullptr, joints), PW_BONE_COUNT_MISMATCH));
    auto two = Skeleton::create({{"root", -1, {0, 0, 0}}, {"tip", 0, {0, 1, 0}}});
    EXPECT(two.ok() && two.value().bone_count().value() == 2 && two.value().name(1).value() == "tip");
    EXPECT(fails_with(Skeleton::create({{"a", -1, {0, 0, 0}}, {"a", 0, {0, 1, 0}}}), PW_INVALID_HIERARCHY));
    EXPECT(fails_with(Skeleton::create({}), PW_NO_BONES));
    EXPECT(fails_with(skel.name(21), PW_INDEX_OUT_OF_RANGE) && skel.name(0).value() == "pelvis");
    // value() of a failed result never hands back a made-up value
    Result<size_t> failed = skel.find("tail");
    EXPECT(!failed.ok() && failed.value_or(7) == 7);
#if defined(POSEWARP_HAS_EXCEPTIONS)
    bool threw = false;
    try {
        (void)failed.value();
    } catch (const std::logic_error& e) {
        threw = std::string(e.what()).find("PW_UNKNOWN_NAME") != std::string::npos;
    }
    EXPECT(threw);
#endif
    EXPECT(fails_with(walk.remap(skel, two.value()), PW_UNMATCHED_BONES));
    EXPECT(walk.remap(skel, skel).ok());

    MorphData md = MorphData::from_clip(walk).value();
    std::vector<float> v;
    EXPECT(md.bone_count().value() == 21 && md.window().value().rate == 15.0f);
    EXPECT(md.sample_times(v).ok() && v.size() == 61 && v[0] == 2.0f);
    EXPECT(md.signal(13, PW_CHANNEL_PITCH, v).ok() && fails_with(md.signal(99, PW_CHANNEL_PITCH, v), PW_INDEX_OUT_OF_RANGE));
    EXPECT(md.band_signal(13, 1, PW_CHANNEL_PITCH, v).ok() && md.low_pass_signal(13, 1, PW_CHANNEL_PITCH, v).ok());
    EXPECT(fails_with(md.band_signal(13, 9, PW_CHANNEL_PITCH, v), PW_INDEX_OUT_OF_RANGE));
    EXPECT(md.rotation(13, 60).ok() && fails_with(md.rotation(13, 61), PW_INDEX_OUT_OF_RANGE));
    EXPECT(md.low_pass_rotation(13, 2, 3.0f).ok() && md.pass_band_rotation(13, 3.0f).ok());
    auto mg = md.with_band_gains({0, 1, 1, 1, 1});
    EXPECT(mg.ok() && fails_with(md.with_band_gains({1}), PW_GAIN_COUNT_MISMATCH));
    EXPECT(mg.value().bake().ok());
    EXPECT(fails_with(MorphData::from_clip(walk, nullptr, static_cast<pw_mode>(7)), PW_INVALID_ARGUMENT));

    Warping w = Warping::create(walk, pose).value();
    EXPECT(w.config().value().schedule.blend2 == 6.0f && w.weight(4.0f).value() == 1.0f);
    EXPECT(fails_with(w.weight(NAN), PW_NON_FINITE));
    EXPECT(w.position(PW_SOURCE_BLENDED, 0, 3.0f).ok());
    EXPECT(fails_with(w.rotation(static_cast<pw_source>(9), 0, 3.0f), PW_INVALID_ARGUMENT));
    std::vector<pw_vec3> pos;
    EXPECT(w.positions(PW_SOURCE_WARPED, 3.0f, pos).ok() && pos.size() == 21);
    pw_quat buf[4];
    EXPECT(fails_with(w.rotations(PW_SOURCE_WARPED, 3.0f, buf, 4), PW_BUFFER_TOO_SMALL));
    EXPECT(w.sample_count().value() == 61 && w.sample_times(v).ok() && v.size() == 61 && v[60] == 6.0f);
    EXPECT(w.pose_euler(13).ok() && fails_with(w.pose_euler(21), PW_INDEX_OUT_OF_RANGE));
    EXPECT(w.band_count().value() == 5 && w.low_pass_rotation(13, 1, 3.0f).ok());
    auto wg = w.with_band_gains({1, 1, 1, 1, 0});
    EXPECT(wg.ok() && fails_with(w.with_band_gains({}), PW_GAIN_COUNT_MISMATCH));
    EXPECT(fails_with(w.morph_data(static_cast<pw_morph_role>(5)), PW_INVALID_ARGUMENT));
    EXPECT(fails_with(Warping::create(walk, Clip::pose(std::vector<pw_quat>(3, pw_quat{0, 0, 0, 1})).value()),
                      PW_BONE_COUNT_MISMATCH));

    MorphData a = w.morph_data(PW_MORPH_SOURCE).value(), b = w.morph_data(PW_MORPH_RESULT).value();
    TimeWarp tw = TimeWarp::create(a, b).value();
    std::vector<pw_index_pair> path;
    EXPECT(tw.path(13, PW_CHANNEL_PITCH, path).ok() && path.size() >= 61 && path.front().target == 0);
    EXPECT(tw.signal(13, PW_CHANNEL_PITCH, v).ok() && v.size() == 61);
    EXPECT(fails_with(tw.path(99, PW_CHANNEL_PITCH, path), PW_INDEX_OUT_OF_RANGE));
    EXPECT(fails_with(tw.signal(13, static_cast<pw_channel>(3), v), PW_INVALID_ARGUMENT));

    // the live layer
    LiveWalk live = LiveWalk::create(walk).value();
    Clip arms = Clip::builtin("arms_raised").value();
    auto layer = Layer::create(live, {&pose, &arms});
    EXPECT(layer.ok() && layer.value().bone_count().value() == 21 && layer.value().pose_count().value() == 2);
    EXPECT(layer.value().bytes().value() > 0);
    pw_quat lq[21], wq[21];
    EXPECT(layer.value().evaluate(3600.0f, {0.0f, 0.0f}, {}, lq, 21).ok());
    EXPECT(walk.rotations(3600.0f, rest).ok());
    for (int b = 0; b < 21; ++b) EXPECT(std::fabs(lq[b].w - rest[b].w) < 1e-6f || std::fabs(lq[b].w + rest[b].w) < 1e-6f);
    std::vector<float> mask(2 * 21, 1.0f);
    EXPECT(layer.value().evaluate(4.0f, {1.0f, 0.4f}, mask, wq, 21).ok());
    EXPECT(fails_with(layer.value().evaluate(4.0f, {1.0f}, {}, lq, 21), PW_COUNT_MISMATCH));
    EXPECT(fails_with(layer.value().evaluate(4.0f, {1.0f, 1.0f}, std::vector<float>(5, 1.0f), lq, 21), PW_COUNT_MISMATCH));
    EXPECT(fails_with(layer.value().evaluate(NAN, {1.0f, 1.0f}, {}, lq, 21), PW_NON_FINITE));
    EXPECT(fails_with(Layer::create(live, {}), PW_COUNT_MISMATCH));
    EXPECT(fails_with(Layer::create(live, {&walk}), PW_COUNT_MISMATCH));  // a pose holds one key
    // a phase of the cycle reads the time phase x cycle; the layer says its form and window
    float cycle = layer.value().cycle().value();
    EXPECT(cycle == walk.duration().value() && layer.value().form().value() == PW_FORM_EULER);
    EXPECT(layer.value().window().value().start == 0.0f && layer.value().window().value().end == cycle);  // the whole walk
    pw_quat pq[21];
    EXPECT(layer.value().evaluate_phase(2.25f, {1.0f, 0.4f}, {}, pq, 21).ok());
    EXPECT(layer.value().evaluate(0.25f * cycle, {1.0f, 0.4f}, {}, lq, 21).ok());
    for (int b = 0; b < 21; ++b) EXPECT(pq[b].x == lq[b].x && pq[b].w == lq[b].w);
    EXPECT(fails_with(layer.value().evaluate_phase(NAN, {1.0f, 1.0f}, {}, lq, 21), PW_NON_FINITE));
    // poses from other files, matched by bone name: the same skeleton gives the same layer
    auto named = Layer::create_named(skel, live, {{&skel, &pose}, {&skel, &arms}});
    EXPECT(named.ok());
    pw_quat nq[21];
    EXPECT(named.value().evaluate(0.4f, {1.0f, 0.4f}, {}, nq, 21).ok());
    EXPECT(layer.value().evaluate(0.4f, {1.0f, 0.4f}, {}, lq, 21).ok());
    for (int b = 0; b < 21; ++b) EXPECT(nq[b].x == lq[b].x && nq[b].w == lq[b].w);
    EXPECT(fails_with(Layer::create_named(skel, live, {{nullptr, &pose}}), PW_NULL_POINTER));
    EXPECT(fails_with(Layer::create(live, {nullptr}), PW_NULL_POINTER));
    pw_layer_config qc = default_layer_config();
    qc.form = PW_FORM_QUATERNION;
    EXPECT(Layer::create(live, {&pose}, &qc).ok());
    qc.form = 9;
    EXPECT(fails_with(Layer::create(live, {&pose}, &qc), PW_INVALID_ARGUMENT));
    pw_schedule sch = default_config().schedule;
    EXPECT(schedule_weight(sch, 2.75f).value() == 0.5f && schedule_weight(sch, 2.75f, PW_RAMP_SMOOTH).value() == 0.5f);
    EXPECT(schedule_weight(sch, 2.3f, PW_RAMP_SMOOTH).value() < schedule_weight(sch, 2.3f).value());
    EXPECT(fails_with(schedule_weight(sch, NAN), PW_NON_FINITE));

    // the feet: contacts and root speed of the built-in walk, and the pass
    auto feet = Feet::create(skel, walk);
    EXPECT(feet.ok());
    std::vector<pw_leg> legs;
    EXPECT(feet.value().legs(legs).ok() && legs.size() == 2 && legs[0].knee == 14);
    std::vector<pw_contact> contacts;
    EXPECT(feet.value().contacts(0, contacts).ok() && !contacts.empty());
    EXPECT(fails_with(feet.value().contacts(5, contacts), PW_INDEX_OUT_OF_RANGE));
    auto speed = feet.value().root_velocity();
    EXPECT(speed.ok() && speed.value().z > 0.5f);
    std::vector<pw_quat> crouched(21);
    Clip crouch = Clip::builtin("crouch").value();
    LiveWalk lw2 = LiveWalk::create(walk).value();
    Layer cl = Layer::create(lw2, {&crouch}).value();
    EXPECT(cl.evaluate(0.2f, {1.0f}, {}, crouched.data(), crouched.size()).ok());
    pw_vec3 root = walk.position(0, 0.2f).value();
    float y0 = root.y;
    std::vector<pw_leg_state> states(2);
    auto ctx = FeetContext::create(feet.value());
    EXPECT(ctx.ok());
    EXPECT(feet.value().apply(ctx.value(), 0.2f, 1.0f, crouched, root, &states).ok() && states[0].active && root.y < y0 - 0.1f);
    EXPECT(fails_with(Feet::create(skel, walk, {pw_leg{13, 15, 14, -1}}), PW_INVALID_HIERARCHY));
    auto lf = Feet::for_layer(skel, cl);
    EXPECT(lf.ok() && lf.value().apply(ctx.value(), 0.2f, std::vector<float>{1.0f}, crouched, root, &states).ok());
    // with a layer's footing no ramps: the foot planted over each whole
    // contact, its lock handed back over the swing after it
    std::vector<pw_contact> layer_contacts;
    EXPECT(lf.value().contacts(0, layer_contacts).ok() && !layer_contacts.empty());
    for (const pw_contact& c : layer_contacts) {
        EXPECT(c.ramp_in == 0.0f && c.ramp_out == 0.0f && c.end != c.start);
    }
    EXPECT(fails_with(lf.value().apply(ctx.value(), 0.2f, std::vector<float>{NAN}, crouched, root), PW_NON_FINITE));
    {
        // the held pass: the caller's locks, zeroed at first
        pw_foot_locks locks{};
        std::vector<pw_quat> held(21);
        EXPECT(cl.evaluate(0.2f, {1.0f}, {}, held.data(), held.size()).ok());
        pw_vec3 hroot = walk.position(0, 0.2f).value();
        EXPECT(lf.value().apply_held(ctx.value(), locks, 0.2f, std::vector<float>{1.0f}, held, hroot, &states).ok());
        EXPECT(locks.held != 0);
        // a crowd in one call: each character its own held call's, bit for bit
        const size_t n = 3, stride = 22;
        std::vector<float> times{0.2f, 0.45f, 0.9f}, weights{1.0f, 0.5f, 0.0f};
        std::vector<pw_quat> crowd((n - 1) * stride + 21);
        std::vector<pw_vec3> roots(n);
        for (size_t c = 0; c < n; ++c) {
            EXPECT(cl.evaluate(times[c], {weights[c]}, {}, crowd.data() + c * stride, 21).ok());
            roots[c] = walk.position(0, times[c]).value();
        }
        std::vector<pw_quat> input = crowd;
        std::vector<pw_foot_locks> crowd_locks(n), one_locks(n);
        std::vector<pw_leg_state> crowd_states(2 * n);
        std::vector<float> drops(n);
        EXPECT(lf.value().apply_batch(ctx.value(), times, weights, &crowd_locks, crowd, stride, roots, &crowd_states,
                                      &drops).ok());
        for (size_t c = 0; c < n; ++c) {
            std::vector<pw_quat> one(input.begin() + c * stride, input.begin() + c * stride + 21);
            pw_vec3 r = walk.position(0, times[c]).value();
            EXPECT(lf.value().apply_held(ctx.value(), one_locks[c], times[c], std::vector<float>{weights[c]}, one, r,
                                         &states).ok());
            EXPECT(std::memcmp(one.data(), crowd.data() + c * stride, 21 * sizeof(pw_quat)) == 0);
            EXPECT(std::memcmp(&r, &roots[c], sizeof r) == 0);
            // (field by field: the struct has padding after `contact`)
            const pw_foot_locks &x = one_locks[c], &y = crowd_locks[c];
            EXPECT(x.held == y.held && std::memcmp(x.contact, y.contact, sizeof x.contact) == 0 &&
                   std::memcmp(x.lap, y.lap, sizeof x.lap) == 0 &&
                   std::memcmp(x.offset, y.offset, sizeof x.offset) == 0 &&
                   std::memcmp(x.turns, y.turns, sizeof x.turns) == 0 &&
                   std::memcmp(x.extra, y.extra, sizeof x.extra) == 0);
            EXPECT(drops[c] == ctx.value().pelvis_drop().value());
            EXPECT(crowd_states[2 * c].active == states[0].active && crowd_states[2 * c + 1].active == states[1].active);
        }
        EXPECT(crowd_locks[0].held != 0);
        // a vector one short is refused before the C call reads it; a NaN
        // time is the library's refusal; neither writes anything
        std::vector<pw_vec3> two_roots(2);
        EXPECT(fails_with(lf.value().apply_batch(ctx.value(), times, weights, &crowd_locks, crowd, stride, two_roots),
                          PW_COUNT_MISMATCH));
        std::vector<float> bad_times{0.2f, NAN, 0.9f};
        std::vector<pw_quat> before = crowd;
        EXPECT(fails_with(lf.value().apply_batch(ctx.value(), bad_times, weights, nullptr, crowd, stride, roots),
                          PW_NON_FINITE));
        EXPECT(std::memcmp(before.data(), crowd.data(), crowd.size() * sizeof(pw_quat)) == 0);
        // on the engine's ground (a step 4 cm up under the second character): its own apply_ground's
        std::vector<pw_ground> grounds(2 * n, pw_ground{0.0f, {0.0f, 1.0f, 0.0f}});
        grounds[2].height = grounds[3].height = 0.04f;
        for (size_t c = 0; c < n; ++c) {
            EXPECT(cl.evaluate(times[c], {weights[c]}, {}, crowd.data() + c * stride, 21).ok());
            roots[c] = walk.position(0, times[c]).value();
        }
        input = crowd;
        EXPECT(lf.value().apply_batch(ctx.value(), times, weights, nullptr, crowd, stride, roots, nullptr, nullptr,
                                      grounds).ok());
        std::vector<pw_quat> one(input.begin() + stride, input.begin() + stride + 21);
        pw_vec3 r = walk.position(0, times[1]).value();
        EXPECT(lf.value().apply_ground(ctx.value(), times[1], std::vector<float>{weights[1]},
                                       Span<pw_ground>(grounds.data() + 2, 2), one, r).ok());
        EXPECT(std::memcmp(one.data(), crowd.data() + stride, 21 * sizeof(pw_quat)) == 0);
        EXPECT(fails_with(lf.value().apply_batch(ctx.value(), times, weights, nullptr, crowd, stride, roots, nullptr,
                                                 nullptr, Span<pw_ground>(grounds.data(), 5)),
                          PW_COUNT_MISMATCH));
        // held on the ground, one character: the batch of that one, bit for bit
        {
            pw_foot_locks a{}, b{};
            std::vector<pw_quat> one_in(input.begin() + stride, input.begin() + stride + 21), by_batch = one_in;
            std::vector<float> t1{times[1]}, w1{weights[1]};
            std::vector<pw_ground> g1(grounds.begin() + 2, grounds.begin() + 4);
            std::vector<pw_vec3> r1{walk.position(0, times[1]).value()};
            std::vector<pw_foot_locks> l1{b};
            pw_vec3 rr = r1[0];
            EXPECT(lf.value().apply_held_ground(ctx.value(), a, times[1], w1, g1, one_in, rr).ok());
            EXPECT(lf.value().apply_batch(ctx.value(), t1, w1, &l1, by_batch, 21, r1, nullptr, nullptr, g1).ok());
            EXPECT(std::memcmp(one_in.data(), by_batch.data(), 21 * sizeof(pw_quat)) == 0 && a.held == l1[0].held);
            EXPECT(fails_with(lf.value().apply_held_ground(ctx.value(), a, times[1], w1, {}, one_in, rr),
                              PW_COUNT_MISMATCH));
        }
    }
    // the footing under the engine's mask: the legs left to the walk, the pelvis barely drops
    std::vector<float> upper(21, 1.0f);
    for (int b = 13; b < 21; ++b) upper[b] = 0.0f;
    auto mf = Feet::for_layer_masked(skel, cl, upper);
    EXPECT(mf.ok());
    std::vector<pw_quat> masked(21);
    EXPECT(cl.evaluate(0.2f, {1.0f}, upper, masked.data(), masked.size()).ok());
    pw_vec3 mroot = walk.position(0, 0.2f).value();
    EXPECT(mf.value().apply(ctx.value(), 0.2f, std::vector<float>{1.0f}, masked, mroot, &states).ok());
    EXPECT(mroot.y > y0 - 0.05f);
    EXPECT(fails_with(Feet::for_layer_masked(skel, cl, std::vector<float>(20, 1.0f)), PW_COUNT_MISMATCH));
    // the layer as an additive pose on the engine's own walk: the layer itself
    {
        std::vector<pw_quat> whole(21), add(21), base(21);
        EXPECT(cl.evaluate(0.7f, {0.8f}, {}, whole.data(), whole.size()).ok());
        EXPECT(cl.evaluate_additive(0.7f, {0.8f}, {}, add.data(), add.size()).ok());
        EXPECT(walk.rotations(0.7f, base).ok());
        EXPECT(apply_additive(base.data(), add.data(), base.size()).ok());
        bool same = true;
        for (size_t b = 0; b < 21; ++b) {
            float d = base[b].x * whole[b].x + base[b].y * whole[b].y + base[b].z * whole[b].z + base[b].w * whole[b].w;
            same = same && std::fabs(std::fabs(d) - 1.0f) < 1e-6f;
        }
        EXPECT(same);
        auto ph = cl.phase_of_time(0.7f + 3.0f * cl.cycle().value());
        EXPECT(ph.ok() && std::fabs(ph.value() * cl.cycle().value() - 0.7f) < 1e-4f);
        EXPECT(cl.evaluate_additive_phase(ph.value(), {0.8f}, {}, add.data(), add.size()).ok());
        std::vector<pw_quat> zero(21, pw_quat{0, 0, 0, 0});
        EXPECT(fails_with(apply_additive(base.data(), zero.data(), base.size()), PW_ZERO_QUATERNION));
    }
    // the per-frame calls as jobs: the same numbers as the calls
    {
        std::vector<pw_quat> byCall(21), byJob(21);
        std::vector<float> w{0.9f};
        EXPECT(cl.evaluate_phase(0.3f, w, {}, byCall.data(), byCall.size()).ok());
        pw_layer_job lj{cl.get(), 0.3f, 1, w.data(), w.size(), nullptr, 0, 0, byJob.data(), byJob.size()};
        EXPECT(validate_job(lj).ok() && run_job(lj).ok());
        bool same = true;
        for (size_t b = 0; b < 21; ++b) same = same && byCall[b].x == byJob[b].x && byCall[b].w == byJob[b].w;
        EXPECT(same);
        lj.by_phase = 3;
        EXPECT(fails_with(validate_job(lj), PW_INVALID_ARGUMENT));
        pw_vec3 r1 = walk.position(0, 0.3f).value(), r2 = r1;
        std::vector<pw_quat> a = byCall, b = byCall;
        EXPECT(lf.value().apply(ctx.value(), 0.3f, w, a, r1).ok());
        pw_feet_job fj{lf.value().get(), ctx.value().get(), 0.3f, w.data(), w.size(), nullptr, 0, b.data(), b.size(), &r2, nullptr, 0, nullptr};
        EXPECT(validate_job(fj).ok() && run_job(fj).ok());
        EXPECT(r1.y == r2.y && a[14].x == b[14].x);
        // with the character's locks, on the engine's ground: the held pass
        pw_foot_locks lk{};
        std::vector<pw_ground> flat(2, pw_ground{0.0f, {0.0f, 1.0f, 0.0f}});
        pw_vec3 r3 = walk.position(0, 0.3f).value();
        std::vector<pw_quat> c = byCall;
        pw_feet_job held = fj;
        held.rotations = c.data();
        held.root = &r3;
        held.ground = flat.data();
        held.ground_count = flat.size();
        held.locks = &lk;
        EXPECT(run_job(held).ok() && lk.held != 0);
        fj.count = 20;
        EXPECT(fails_with(run_job(fj), PW_BONE_COUNT_MISMATCH));
    }
    // on the engine's ground: probe, look up, apply; a step 0.2 up under both feet lifts the body
    std::vector<pw_quat> grounded(21);
    EXPECT(cl.evaluate(0.2f, {1.0f}, {}, grounded.data(), grounded.size()).ok());
    pw_vec3 groot = walk.position(0, 0.2f).value();
    std::vector<pw_vec3> probes;
    EXPECT(lf.value().probe(ctx.value(), 0.2f, std::vector<float>{1.0f}, grounded, groot, probes).ok() &&
           probes.size() == 2);
    std::vector<pw_ground> step(2, pw_ground{0.2f, {0.0f, 1.0f, 0.0f}});
    std::vector<pw_quat> flat_rot = grounded;
    pw_vec3 flat_root = groot;
    EXPECT(lf.value().apply(ctx.value(), 0.2f, std::vector<float>{1.0f}, flat_rot, flat_root).ok());
    EXPECT(lf.value().apply_ground(ctx.value(), 0.2f, std::vector<float>{1.0f}, step, grounded, groot, &states).ok());
    EXPECT(groot.y > flat_root.y + 0.1f);
    // the same ground looked up inside the pass: the same answer
    std::vector<pw_quat> looked(21);
    EXPECT(cl.evaluate(0.2f, {1.0f}, {}, looked.data(), looked.size()).ok());
    pw_vec3 lroot = walk.position(0, 0.2f).value();
    size_t calls = 0;
    auto lookup = [&](const pw_vec3* at, size_t n, pw_ground* out) noexcept {
        ++calls;
        for (size_t l = 0; l < n; ++l) {
            EXPECT(at[l].x == probes[l].x && at[l].z == probes[l].z);
            out[l] = pw_ground{0.2f, {0.0f, 1.0f, 0.0f}};
        }
    };
    EXPECT(lf.value().apply_ground_lookup(ctx.value(), 0.2f, std::vector<float>{1.0f}, lookup, looked, lroot).ok());
    EXPECT(calls == 1 && lroot.y == groot.y && looked[13].w == grounded[13].w && looked[14].x == grounded[14].x);
    {
        // held, with the ground looked up: the held pass on that ground
        auto up = [](const pw_vec3*, size_t n, pw_ground* out) noexcept {
            for (size_t l = 0; l < n; ++l) out[l] = pw_ground{0.2f, {0.0f, 1.0f, 0.0f}};
        };
        pw_foot_locks a{}, b{};
        std::vector<pw_quat> r1(21), r2;
        EXPECT(cl.evaluate(0.2f, {1.0f}, {}, r1.data(), r1.size()).ok());
        r2 = r1;
        pw_vec3 p1 = walk.position(0, 0.2f).value(), p2 = p1;
        std::vector<pw_ground> at02(2, pw_ground{0.2f, {0.0f, 1.0f, 0.0f}});
        EXPECT(lf.value().apply_held_ground_lookup(ctx.value(), a, 0.2f, std::vector<float>{1.0f}, up, r1, p1).ok());
        EXPECT(lf.value().apply_held_ground(ctx.value(), b, 0.2f, std::vector<float>{1.0f}, at02, r2, p2).ok());
        EXPECT(std::memcmp(r1.data(), r2.data(), 21 * sizeof(pw_quat)) == 0 && p1.y == p2.y && a.held == b.held);
    }
    std::vector<pw_ground> down(2, pw_ground{0.0f, {0.0f, -1.0f, 0.0f}});
    EXPECT(fails_with(lf.value().apply_ground(ctx.value(), 0.2f, std::vector<float>{1.0f}, down, grounded, groot),
                      PW_INVALID_WEIGHT));
    EXPECT(fails_with(lf.value().apply_ground(ctx.value(), 0.2f, std::vector<float>{1.0f},
                                              Span<pw_ground>(step.data(), 1), grounded, groot),
                      PW_COUNT_MISMATCH));
    // the two-bone IK alone
    pw_two_bone_ik job{{0, 1, 0}, {0, 0.56f, 0.08f}, {0, 0.14f, 0.02f}, {0.1f, 0.3f, 0.1f}, {0, 0, 1}, 1.0f, 1.0f};
    auto ik = Feet::two_bone_ik(job);
    EXPECT(ik.ok() && ik.value().reached);
    job.weight = 2.0f;
    EXPECT(fails_with(Feet::two_bone_ik(job), PW_INVALID_WEIGHT));
    std::vector<pw_quat> short_rot(20);
    EXPECT(fails_with(feet.value().apply(ctx.value(), 0.2f, 1.0f, short_rot, root), PW_BONE_COUNT_MISMATCH));
    // a context made for feet of one leg does not fit feet of two
    auto one_leg = Feet::create(skel, walk, {pw_leg{13, 14, 15, -1}});
    EXPECT(one_leg.ok());
    auto one_ctx = FeetContext::create(one_leg.value());
    EXPECT(one_ctx.ok() && fails_with(feet.value().apply(one_ctx.value(), 0.2f, 1.0f, crouched, root), PW_COUNT_MISMATCH));

#if defined(POSEWARP_FEATURE_IO)
    const char* dir = std::getenv("POSEWARP_TEST_SCRATCH");
    std::string file = std::string(dir ? dir : ".") + "/cpp_hpp_walk.bvh";
    EXPECT(bvh::save_clip(file.c_str(), skel, walk, 30.0f).ok());
    EXPECT(fails_with(bvh::save_clip(file.c_str(), skel, walk, -1.0f), PW_INVALID_SAMPLE_RATE));
    auto loaded = bvh::load_file(file.c_str());
    EXPECT(loaded.ok() && loaded.value().clip.bone_count().value() == 21);
    EXPECT(std::fabs(loaded.value().clip.key_time(0, 1).value() - 1.0f / 30.0f) < 1e-6f);
    EXPECT(fails_with(bvh::load_file("/nonexistent/x.bvh"), PW_IO_ERROR));
    EXPECT(fails_with(bvh::load_memory({'H', 'I'}), PW_PARSE_ERROR));
    EXPECT(w.save_bvh(file.c_str(), skel, PW_SOURCE_WARPED, {2.0f, 6.0f, 15.0f}).ok());
    EXPECT(bvh::save_layer(file.c_str(), skel, cl, {1.0f}, &feet.value(), {0.0f, 2.2f, 30.0f}).ok());
    EXPECT(fails_with(bvh::save_layer(file.c_str(), skel, cl, {1.0f, 2.0f}, nullptr, {0.0f, 2.2f, 30.0f}),
                      PW_COUNT_MISMATCH));
    EXPECT(fails_with(gltf::load_file("/nonexistent/x.glb"), PW_IO_ERROR));
    EXPECT(fails_with(gltf::load_memory({'{', '}'}), PW_PARSE_ERROR));
    EXPECT(fails_with(gltf::animation_count("/nonexistent/x.glb"), PW_IO_ERROR));
    EXPECT(fails_with(gltf::animation_name("/nonexistent/x.glb", 0), PW_IO_ERROR));
    // glTF export: the walk, a warp and a layer; the walk read back
    std::string glb = std::string(dir ? dir : ".") + "/cpp_hpp_walk.glb";
    EXPECT(gltf::save_clip(glb.c_str(), skel, walk, 30.0f).ok());
    auto back = gltf::load_file(glb.c_str());
    EXPECT(back.ok() && back.value().clip.bone_count().value() == 21);
    EXPECT(back.ok() && back.value().skeleton.name(13).value() == skel.name(13).value());
    EXPECT(fails_with(gltf::save_clip((glb + ".fbx").c_str(), skel, walk, 30.0f), PW_INVALID_ARGUMENT));
    EXPECT(w.save_gltf((std::string(dir ? dir : ".") + "/cpp_hpp_warp.gltf").c_str(), skel, PW_SOURCE_BLENDED,
                       {2.0f, 6.0f, 15.0f})
               .ok());
    EXPECT(gltf::save_layer(glb.c_str(), skel, cl, {1.0f}, &feet.value(), {0.0f, 2.2f, 30.0f}).ok());
    EXPECT(fails_with(gltf::save_layer(glb.c_str(), skel, cl, {1.0f}, nullptr, {2.0f, 1.0f, 30.0f}),
                      PW_INVALID_WINDOW));
    // into the user's own file: the document kept, the bake added by name
    {
        std::string into = std::string(dir ? dir : ".") + "/cpp_hpp_into.glb";
        EXPECT(gltf::save_layer_into(glb.c_str(), into.c_str(), "crouched", skel, cl, {0.5f}, &feet.value(),
                                     {0.0f, 1.0f, 30.0f})
                   .ok());
        EXPECT(gltf::animation_count(into.c_str()).value() == 2);
        EXPECT(gltf::animation_name(into.c_str(), 1).value() == "crouched");
        auto added = gltf::load_file(into.c_str(), "crouched");
        EXPECT(added.ok() && added.value().skeleton.name(13).value() == skel.name(13).value());
        EXPECT(fails_with(gltf::save_layer_into(into.c_str(), into.c_str(), "crouched", skel, cl, {0.5f}, nullptr,
                                                {0.0f, 1.0f, 30.0f}),
                          PW_INVALID_ARGUMENT));
        EXPECT(gltf::animation_count(into.c_str()).value() == 2);  // the refused save changed nothing
    }
#endif
    // the gait set: walk and run blended in step by speed
    {
        const Clip* cycles[] = {&walk, &run};
        auto gait = Gait::create(skel, cycles);
        EXPECT(gait.ok() && gait.value().cycle_count().value() == 2);
        std::vector<float> speeds;
        EXPECT(gait.value().speeds(speeds).ok() && speeds.size() == 2 && speeds[0] < speeds[1]);
        float weights[2] = {0, 0}, duration = 0;
        EXPECT(gait.value().weights_for_speed(0.5f * (speeds[0] + speeds[1]), weights, 2, &duration).ok());
        EXPECT(weights[0] > 0 && weights[1] > 0 && duration > 0);
        // the blend's own speed is the speed asked for, inside the set's span
        auto blended = gait.value().speed({weights[0], weights[1]});
        EXPECT(blended.ok() && std::fabs(blended.value() - 0.5f * (speeds[0] + speeds[1])) < 1e-3f);
        EXPECT(fails_with(gait.value().speed({0.0f, 0.0f}), PW_INVALID_WEIGHT));
        auto next = gait.value().advance(0.9f, 0.1f, {weights[0], weights[1]});
        EXPECT(next.ok() && next.value() >= 0.0f && next.value() < 1.0f);
        auto ctx = GaitContext::create(gait.value());
        std::vector<pw_quat> out(21);
        EXPECT(ctx.value().evaluate(gait.value(), 0.25f, {weights[0], weights[1]}, out.data(), out.size()).ok());
        EXPECT(fails_with(ctx.value().evaluate(gait.value(), 0.25f, {1.0f}, out.data(), out.size()), PW_COUNT_MISMATCH));
        EXPECT(fails_with(gait.value().weights_for_speed(NAN, weights, 2), PW_NON_FINITE));
        EXPECT(fails_with(gait.value().advance(0.0f, 0.1f, {0.0f, 0.0f}), PW_INVALID_WEIGHT));
        const Clip* one[] = {&walk};
        EXPECT(fails_with(Gait::create(skel, one), PW_TOO_LARGE));
        EXPECT(gait.value().cycle_time(0, 0.5f).ok() && fails_with(gait.value().cycle_time(2, 0.5f), PW_INDEX_OUT_OF_RANGE));
        EXPECT(ctx.value().stride_warp(gait.value(), pw_vec3{0, 0, 1}, 1.5f, out.data(), out.size()).ok());
        EXPECT(fails_with(ctx.value().stride_warp(gait.value(), pw_vec3{0, 0, 1}, 3.0f, out.data(), out.size()),
                          PW_INVALID_WEIGHT));
        // each leg by its own scale (the frame call's: 1 + (stride - 1) x stance)
        auto split = cadence_and_stride(4.0f);
        EXPECT(split.cadence == 2.0f && split.stride == 2.0f && cadence_and_stride(1.0f).cadence == 1.0f);
        auto stance = gait.value().stance(0, 0.2f, {weights[0], weights[1]});
        EXPECT(stance.ok() && stance.value() >= 0.0f && stance.value() <= 1.0f);
        EXPECT(fails_with(gait.value().stance(5, 0.2f, {weights[0], weights[1]}), PW_INDEX_OUT_OF_RANGE));
        EXPECT(ctx.value().stride_warp_legs(gait.value(), pw_vec3{0, 0, 1}, {1.5f, 1.0f}, out.data(), out.size()).ok());
        EXPECT(fails_with(ctx.value().stride_warp_legs(gait.value(), pw_vec3{0, 0, 1}, {1.5f}, out.data(), out.size()),
                          PW_COUNT_MISMATCH));
        // one character's frame in one call, and a bad one
        float next_phase = 0, blend[2] = {0, 0};
        pw_vec3 root{};
        pw_gait_job job{gait.value().get(), ctx.value().get(), 0.3f, 1.0f / 60.0f, 2.0f, pw_vec3{0, 0, 1}, nullptr,
                        nullptr, 0, out.data(), out.size(), &root, &next_phase, blend, 2, nullptr};
        EXPECT(run_job(job).ok() && next_phase > 0.3f && blend[0] + blend[1] > 0.99f);
        job.dt = NAN;
        EXPECT(fails_with(run_job(job), PW_NON_FINITE));
        // a crowd in one call, each character the single call's
        {
            LiveWalk crowd_walk = LiveWalk::create(walk).value();
            auto layer = Layer::create(crowd_walk, {&crouch});
            std::vector<float> times{0.1f, 1.7f, 3.3f}, ws{0.2f, 1.0f, 0.6f};
            std::vector<pw_quat> crowd(3 * 21), one(21);
            EXPECT(layer.value().evaluate_batch(times, ws, {}, crowd.data(), crowd.size(), 21).ok());
            bool same = true;
            for (size_t c = 0; c < 3; ++c) {
                EXPECT(layer.value().evaluate(times[c], {ws[c]}, {}, one.data(), one.size()).ok());
                same = same && std::memcmp(one.data(), crowd.data() + 21 * c, 21 * sizeof(pw_quat)) == 0;
            }
            EXPECT(same);
            EXPECT(fails_with(layer.value().evaluate_batch(times, ws, {}, crowd.data(), crowd.size(), 20),
                              PW_BUFFER_TOO_SMALL));
        }
        // the feet pass after the blend: locks kept by the caller
        pw_gait_locks locks{};
        auto c = gait.value().contact(0, 0.2f, {weights[0], weights[1]});
        EXPECT(c.ok() && c.value() >= 0.0f && c.value() <= 1.0f);
        EXPECT(fails_with(gait.value().contact(5, 0.2f, {weights[0], weights[1]}), PW_INDEX_OUT_OF_RANGE));
        pw_vec3 planted_root{0.0f, 0.9f, 0.0f};
        EXPECT(ctx.value().evaluate(gait.value(), 0.2f, {weights[0], weights[1]}, out.data(), out.size()).ok());
        EXPECT(ctx.value().plant(gait.value(), 0.2f, {weights[0], weights[1]}, pw_vec3{0, 0, -0.02f}, locks,
                                 out.data(), out.size(), planted_root).ok());
        EXPECT(fails_with(ctx.value().plant(gait.value(), NAN, {weights[0], weights[1]}, pw_vec3{0, 0, 0}, locks,
                                            out.data(), out.size(), planted_root),
                          PW_NON_FINITE));
    }
    return fails;
}
