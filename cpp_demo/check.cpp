// Checks a headless run of the demo: usage posewarp_demo_check DIR DUMP FRAMES POSE
//  - every frame is not blank, and consecutive frames differ where the motion moves;
//  - the stick-man stays inside the frame (every joint projects inside it);
//  - the dumped joint positions equal the library's for the same view and time
//    (computed here through the C API for the views that map to one call, and
//    through the demo's scene code for the others), within 1e-4.
#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "scene.hpp"

static int failed = 0, passed = 0;
#define CHECK(x, ...)                                   \
    do {                                                \
        if (x) {                                        \
            ++passed;                                   \
        } else {                                        \
            ++failed;                                   \
            std::fprintf(stderr, "demo_check: " __VA_ARGS__); \
            std::fprintf(stderr, "\n");                 \
        }                                               \
    } while (0)

struct Row {
    int view, frame;
    float t;
    size_t joint;
    double x, y, z, sx, sy;
};

// Joints straight from the C API: rotations of the view's source, root from the walk (or pose).
static bool library_joints(const demo::Scene& s, int view, float t, std::vector<pw_vec3>& out) {
    std::vector<pw_quat> rot(21);
    pw_vec3 root{};
    pw_status st;
    switch (view) {
        case demo::WALK: st = pw_clip_rotations(s.walk.get(), t, rot.data(), rot.size()); break;
        case demo::SAMPLED: st = pw_warping_rotations(s.warp.get(), PW_SOURCE_SAMPLED, t, rot.data(), rot.size()); break;
        case demo::PASS_BAND: st = pw_warping_rotations(s.warp_gained.get(), PW_SOURCE_PASS_BAND, t, rot.data(), rot.size()); break;
        case demo::POSE: st = pw_clip_rotations(s.pose.get(), 0.0f, rot.data(), rot.size()); break;
        case demo::BLENDED: st = pw_warping_rotations(s.warp.get(), PW_SOURCE_BLENDED, t, rot.data(), rot.size()); break;
        default: return s.joints(view, t, out).ok();
    }
    if (st != PW_OK) return false;
    if (pw_clip_position(view == demo::POSE ? s.pose.get() : s.walk.get(), 0, t, &root) != PW_OK) return false;
    out.resize(21);
    return pw_skeleton_joint_positions(s.skeleton.get(), rot.data(), rot.size(), &root, out.data(), out.size()) == PW_OK;
}

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: posewarp_demo_check DIR DUMP FRAMES POSE\n");
        return 2;
    }
    std::string dir = argv[1];
    int frames = std::atoi(argv[3]);
    demo::Scene scene;
    if (std::string e = scene.build(argv[4]); !e.empty()) {
        std::fprintf(stderr, "demo_check: %s\n", e.c_str());
        return 1;
    }
    std::map<std::pair<int, int>, std::vector<Row>> rows;
    std::ifstream in(argv[2]);
    for (std::string line; std::getline(in, line);) {
        Row r{};
        std::istringstream ss(line);
        ss >> r.view >> r.frame >> r.t >> r.joint >> r.x >> r.y >> r.z >> r.sx >> r.sy;
        if (ss) rows[{r.view, r.frame}].push_back(r);
    }
    CHECK(!rows.empty(), "the dump %s is empty", argv[2]);
    for (int view = 1; view <= demo::VIEWS; ++view) {
        std::vector<unsigned char> prev;
        for (int f = 0; f < frames; ++f) {
            char name[512];
            std::snprintf(name, sizeof name, "%s/view%d_frame%03d.png", dir.c_str(), view, f);
            int w = 0, h = 0, n = 0;
            unsigned char* px = stbi_load(name, &w, &h, &n, 3);
            CHECK(px != nullptr, "cannot read %s", name);
            if (!px) continue;
            std::vector<unsigned char> img(px, px + size_t(w) * h * 3);
            stbi_image_free(px);
            size_t dark = 0;
            for (size_t k = 0; k + 2 < img.size(); k += 3)
                if (img[k] + img[k + 1] + img[k + 2] < 450) ++dark;
            CHECK(dark > 300, "%s is blank (%zu drawn pixels)", name, dark);
            if (!prev.empty() && view != demo::POSE) {
                size_t diff = 0;
                for (size_t k = 0; k < img.size(); ++k) diff += img[k] != prev[k];
                CHECK(diff > 100, "%s does not differ from the frame before", name);
            }
            prev = img;
            const auto& r = rows[{view, f}];
            CHECK(r.size() == 21, "view %d frame %d: %zu joints dumped", view, f, r.size());
            if (r.size() != 21) continue;
            std::vector<pw_vec3> lib;
            CHECK(library_joints(scene, view, r[0].t, lib), "view %d: the library failed: %s", view,
                  posewarp::last_error().c_str());
            for (const Row& j : r) {
                CHECK(j.sx >= 0 && j.sx < w && j.sy >= 0 && j.sy < h, "view %d frame %d joint %zu at (%.0f, %.0f) is outside the %dx%d frame",
                      view, f, j.joint, j.sx, j.sy, w, h);
                if (lib.size() == 21) {
                    double d = std::fabs(j.x - lib[j.joint].x) + std::fabs(j.y - lib[j.joint].y) + std::fabs(j.z - lib[j.joint].z);
                    CHECK(d < 1e-4, "view %d frame %d joint %zu: dumped position differs from the library's by %g", view, f, j.joint, d);
                }
            }
        }
    }
    std::printf("demo_check: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
