// C++17 against the C header: RAII ownership with unique_ptr, and one
// warping read from several threads at once (the documented thread-safety rule).
#include "posewarp.h"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace {

int passed = 0, failed = 0;

void check(bool ok, const char* what, int line) {
    if (ok) {
        ++passed;
    } else {
        ++failed;
        std::fprintf(stderr, "test_cpp_api.cpp:%d: CHECK failed: %s\n", line, what);
    }
}
#define CHECK(x) check((x), #x, __LINE__)

struct ClipDeleter {
    void operator()(pw_clip* c) const noexcept { pw_clip_free(c); }
};
struct WarpDeleter {
    void operator()(pw_warping* w) const noexcept { pw_warping_free(w); }
};
using Clip = std::unique_ptr<pw_clip, ClipDeleter>;
using Warping = std::unique_ptr<pw_warping, WarpDeleter>;

std::string last_error() {
    std::string s(pw_last_error(nullptr, 0), '\0');
    pw_last_error(s.data(), s.size() + 1);
    return s;
}

Clip builtin(const char* name) {
    pw_clip* c = nullptr;
    if (pw_clip_builtin(name, &c) != PW_OK) return Clip{};
    return Clip{c};
}

}  // namespace

int main() {
    Clip walk = builtin("walk"), pose = builtin("arms_raised");
    CHECK(walk && pose);
    CHECK(!builtin("nope"));
    CHECK(last_error().find("nope") != std::string::npos);

    pw_warping* raw = nullptr;
    pw_warp_config cfg = pw_warp_config_default();
    CHECK(pw_warping_new(walk.get(), pose.get(), &cfg, PW_MODE_CLEAN, &raw) == PW_OK);
    Warping warp{raw};
    size_t bones = 0;
    CHECK(pw_warping_bone_count(warp.get(), &bones) == PW_OK && bones == 21);

    // Reference values on this thread, then the same reads from four threads at once.
    const std::vector<float> times = {0.5f, 2.2f, 3.0f, 4.0f, 5.1f, 6.5f};
    std::vector<pw_quat> expect(times.size() * bones);
    for (size_t i = 0; i < times.size(); ++i)
        CHECK(pw_warping_rotations(warp.get(), PW_SOURCE_BLENDED, times[i], &expect[i * bones], bones) == PW_OK);

    std::atomic<int> mismatches{0};
    std::vector<std::thread> pool;
    for (int t = 0; t < 4; ++t) {
        pool.emplace_back([&] {
            std::vector<pw_quat> out(bones);
            for (int rep = 0; rep < 500; ++rep) {
                for (size_t i = 0; i < times.size(); ++i) {
                    if (pw_warping_rotations(warp.get(), PW_SOURCE_BLENDED, times[i], out.data(), out.size()) != PW_OK) {
                        ++mismatches;
                        continue;
                    }
                    for (size_t b = 0; b < bones; ++b) {
                        const pw_quat &a = out[b], &e = expect[i * bones + b];
                        if (a.x != e.x || a.y != e.y || a.z != e.z || a.w != e.w) ++mismatches;
                    }
                }
            }
        });
    }
    for (auto& th : pool) th.join();
    CHECK(mismatches.load() == 0);

    // Errors on worker threads stay on their threads.
    std::thread([&] {
        pw_quat q;
        CHECK(pw_warping_rotation(warp.get(), PW_SOURCE_WARPED, 99, 3.0f, &q) == PW_INDEX_OUT_OF_RANGE);
        CHECK(last_error().find("bone index 99") != std::string::npos);
    }).join();
    CHECK(last_error().find("bone index 99") == std::string::npos);

    // The raised left arm: at full warp its bank is the pose's, about 165 degrees.
    pw_euler e{};
    CHECK(pw_warping_pose_euler(warp.get(), 6, &e) == PW_OK);
    CHECK(std::fabs(e.bank - 165.0f * 3.14159265f / 180.0f) < 1e-3f);

    std::printf("cpp_api: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
