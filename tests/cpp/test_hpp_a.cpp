// C++ tests of posewarp.hpp (first translation unit; test_hpp_b.cpp is the second,
// so a missing `inline` in the header fails the link).
#include "posewarp.hpp"

#include <cmath>
#include <cstdio>
#include <type_traits>

int hpp_alone_probe();
int second_tu_checks();
int every_wrapper_checks();

static int passed = 0, failed = 0;
#define CHECK(x)                                                                 \
    do {                                                                         \
        if (x) {                                                                 \
            ++passed;                                                            \
        } else {                                                                 \
            ++failed;                                                            \
            std::fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #x); \
        }                                                                        \
    } while (0)

using namespace posewarp;

int main() {
    static_assert(!std::is_copy_constructible_v<Clip>, "owners are move-only");
    static_assert(std::is_nothrow_move_constructible_v<Warping>, "and cheap to move");

    auto walk = Clip::builtin("walk");
    auto pose = Clip::builtin("crouch");
    CHECK(walk.ok() && pose.ok());
    auto missing = Clip::builtin("moonwalk");
    CHECK(!missing.ok() && missing.status().code == PW_UNKNOWN_NAME);
    CHECK(missing.status().message.find("moonwalk") != std::string::npos);

    auto warp = Warping::create(walk.value(), pose.value());
    CHECK(warp.ok());
    std::vector<pw_quat> q;
    CHECK(warp.value().rotations(PW_SOURCE_BLENDED, 4.0f, q).ok() && q.size() == 21);

    // moved-from owners are empty and free nothing twice
    Clip moved = std::move(walk.value());
    CHECK(moved && !walk.value());
    Clip other;
    other = std::move(moved);
    CHECK(other.bone_count().value() == 21);
    CHECK(!Clip().bone_count().ok() && Clip().bone_count().status().code == PW_NULL_POINTER);

    // statuses carry the library's message; no exceptions needed
    Status s = warp.value().rotation(PW_SOURCE_WARPED, 99, 3.0f).status();
    CHECK(!s.ok() && s.code == PW_INDEX_OUT_OF_RANGE && s.message.find("99") != std::string::npos);

#if defined(POSEWARP_WITH_GLM)
    // GLM conversions go through named fields: glm::quat(w, x, y, z)
    pw_quat raw{0.1f, 0.2f, 0.3f, 0.9273618f};
    glm::quat g = to_glm(raw);
    CHECK(g.w == raw.w && g.x == raw.x && g.y == raw.y && g.z == raw.z);
    pw_quat back = from_glm(g);
    CHECK(back.x == raw.x && back.w == raw.w);
    std::vector<glm::quat> gq;
    CHECK(warp.value().rotations(PW_SOURCE_BLENDED, 4.0f, gq).ok() && gq.size() == 21);
    CHECK(std::fabs(gq[14].w - q[14].w) < 1e-7f && std::fabs(gq[14].x - q[14].x) < 1e-7f);
#endif

#if defined(POSEWARP_HAS_EXCEPTIONS)
    bool threw = false;
    try {
        Clip c = Clip::builtin("nope").value_or_throw();
        (void)c;
    } catch (const std::runtime_error& e) {
        threw = std::string(e.what()).find("PW_UNKNOWN_NAME") != std::string::npos;
    }
    CHECK(threw);
#endif

    auto skel = Skeleton::builtin();
    CHECK(skel.ok() && skel.value().name(14).value() == "calf_l" && skel.value().parent(14).value() == 13);
    CHECK(skel.value().name(99).status().code == PW_INDEX_OUT_OF_RANGE);
    std::vector<pw_vec3> joints;
    CHECK(skel.value().joint_positions(q, nullptr, joints).ok() && joints.size() == 21);

    auto md = warp.value().morph_data(PW_MORPH_RESULT);
    CHECK(md.ok() && md.value().sample_count().value() == 61 && md.value().band_count().value() == 5);
    auto src = warp.value().morph_data(PW_MORPH_SOURCE);
    auto tw = TimeWarp::create(md.value(), src.value());
    std::vector<pw_index_pair> path;
    CHECK(tw.ok() && tw.value().path(13, PW_CHANNEL_PITCH, path).ok() && !path.empty());
    auto legacy_tw = TimeWarp::create(md.value(), src.value(), PW_MODE_LEGACY);
    CHECK(legacy_tw.ok() && legacy_tw.value().path(13, PW_CHANNEL_PITCH, path).ok() && path.back().target == 60);

    CHECK(every_wrapper_checks() == 0);
    CHECK(hpp_alone_probe() == 0);
    CHECK(second_tu_checks() == 0);
    std::printf("cpp_hpp: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
