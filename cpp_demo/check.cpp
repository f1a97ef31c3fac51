// Checks a headless run of the demo:
//   posewarp_demo_check DIR DUMP FRAMES WALK POSE [VIEW]
// (WALK - for the built-in walk; the demo's --walk and --pose; VIEW the
// demo's --view, for a run of one view), reading the
// frames and the demo's --dump:
//  - every frame is there, not blank, and moves from the frame before;
//  - the dumped joints equal the library's for the same view and time (through
//    the C API for the views that map to one call, the demo's scene code for
//    the others), within 1e-4 of the figure's height;
//  - framing: both figures lie inside the frame and fill a fair part of it
//    (their joints span at least 30 % of its height);
//  - the HUD: every text box lies inside the frame;
//  - ground contact: with the feet pass on, in the live layer, an ankle the
//    walk has planted (away from the contact's ramps) stands where the
//    walk's does, within 2 % of the figure's height (on the run's --terrain,
//    as high above the terrain under it as the walk's above its floor);
//  - foot skate: over the live layer sampled at 60 fps (the dump's "ankle"
//    rows, in the world), a firmly planted ankle drifts from the walk's own
//    ankle (a planted foot rolls) at most 0.5 % of the figure's height (9 mm
//    on the stick-man) within one contact.
// Prints "demo_check: N passed, N failed"; exits 1 on any failure.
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
#define CHECK(x, ...)                                         \
    do {                                                      \
        if (x) {                                              \
            ++passed;                                         \
        } else {                                              \
            ++failed;                                         \
            if (failed <= 40) {                               \
                std::fprintf(stderr, "demo_check: " __VA_ARGS__); \
                std::fprintf(stderr, "\n");                   \
            }                                                 \
        }                                                     \
    } while (0)

struct Row {
    int view, frame;
    float t;
    size_t joint;
    double x, y, z, sx, sy;
};
struct Frame {
    std::vector<Row> joints;
    std::vector<std::pair<double, double>> walk;  // screen positions of the walk's joints
    std::vector<std::vector<double>> text;        // x0 y0 x1 y1
    std::vector<std::vector<double>> feet;        // leg planted view_y walk_y ground
    double height = 0, ground = 0;
    int feet_on = 0, w = 0, h = 0, terrain = 0;
};

// Joints straight from the C API: rotations of the view's source, root from the walk.
static bool library_joints(const demo::Scene& s, int view, float t, std::vector<pw_vec3>& out) {
    size_t n = s.skeleton.bone_count().value();
    std::vector<pw_quat> rot(n);
    pw_vec3 root{};
    pw_status st;
    switch (view) {
        case demo::WALK: st = pw_clip_rotations(s.walk.get(), t, rot.data(), rot.size()); break;
        case demo::SAMPLED: st = pw_warping_rotations(s.warp.get(), PW_SOURCE_SAMPLED, t, rot.data(), rot.size()); break;
        case demo::PASS_BAND:
            st = pw_warping_rotations(s.warp_gained.get(), PW_SOURCE_PASS_BAND, t, rot.data(), rot.size());
            break;
        case demo::POSE: st = pw_clip_rotations(s.pose.get(), 0.0f, rot.data(), rot.size()); break;
        case demo::BLENDED: st = pw_warping_rotations(s.warp.get(), PW_SOURCE_BLENDED, t, rot.data(), rot.size()); break;
        default: return s.joints(view, t, out).ok();
    }
    if (st != PW_OK) return false;
    if (pw_clip_position(s.walk.get(), 0, t, &root) != PW_OK) return false;
    std::vector<pw_transform> model(n);
    if (pw_skeleton_model_transforms(s.skeleton.get(), rot.data(), rot.size(), &root, model.data(), model.size()) != PW_OK)
        return false;
    out.clear();
    for (const pw_transform& m : model) out.push_back(m.position);
    return true;
}

// Whether `t` lies in a contact of leg `l` away from its ramps (the library's, from pw_feet_contacts).
static bool firmly_planted(const demo::Scene& s, size_t l, float t) {
    float d = s.walk.duration().value();
    float p = d > 0 ? t - std::floor(t / d) * d : t;
    for (const pw_contact& c : s.contacts[l]) {
        float len = c.end >= c.start ? c.end - c.start : c.end + d - c.start;
        float since = p - c.start;
        if (since < 0) since += d;
        if (since >= c.ramp_in + 0.02f && since <= len - c.ramp_out - 0.02f) return true;
    }
    return false;
}

int main(int argc, char** argv) {
    if (argc != 6 && argc != 7) {
        std::fprintf(stderr, "usage: posewarp_demo_check DIR DUMP FRAMES WALK POSE [VIEW]\n");
        return 2;
    }
    // a run of one view (the demo's --view) checks that view alone
    const int only = argc == 7 ? std::atoi(argv[6]) : 0;
    if (argc == 7 && (only < 1 || only > demo::VIEWS)) {
        std::fprintf(stderr, "demo_check: VIEW takes 1 to %d\n", demo::VIEWS);
        return 2;
    }
    std::string dir = argv[1];
    int frames = std::atoi(argv[3]);
    demo::Scene scene;
    scene.feet_on = true;
    std::string walk_spec = argv[4] == std::string("-") ? "" : argv[4];
    if (std::string e = scene.build(walk_spec, argv[5]); !e.empty()) {
        std::fprintf(stderr, "demo_check: %s\n", e.c_str());
        return 1;
    }
    const size_t bones = scene.skeleton.bone_count().value();
    std::map<std::pair<int, int>, Frame> rows;
    struct Ankle {
        float t;
        size_t leg;
        double x, y, z;
        // the walk's own ankle then
        double wx, wy, wz;
    };
    std::vector<Ankle> ankles;
    struct GaitAnkle {
        float t;
        size_t leg;
        double contact, x, y, z;
    };
    std::vector<GaitAnkle> gait_ankles;
    std::ifstream in(argv[2]);
    for (std::string line; std::getline(in, line);) {
        std::istringstream ss(line);
        std::string tag;
        ss >> tag;
        int view = 0, f = 0;
        if (tag == "gaitspeed") {
            float from, v;
            if (ss >> from >> v) scene.gait_speeds.push_back({from, v});
            continue;
        }
        if (tag == "gaitankle") {
            GaitAnkle a{};
            if (ss >> a.t >> a.leg >> a.contact >> a.x >> a.y >> a.z) gait_ankles.push_back(a);
            continue;
        }
        if (tag == "ankle") {
            Ankle a{};
            if (ss >> a.t >> a.leg >> a.x >> a.y >> a.z >> a.wx >> a.wy >> a.wz) ankles.push_back(a);
            continue;
        }
        if (tag == "walk" || tag == "text" || tag == "foot" || tag == "frame") {
            ss >> view >> f;
            Frame& fr = rows[{view, f}];
            if (tag == "walk") {
                size_t j;
                double x, y;
                if (ss >> j >> x >> y) fr.walk.push_back({x, y});
            } else if (tag == "text") {
                std::vector<double> b(4);
                if (ss >> b[0] >> b[1] >> b[2] >> b[3]) fr.text.push_back(b);
            } else if (tag == "foot") {
                std::vector<double> b(5);
                if (ss >> b[0] >> b[1] >> b[2] >> b[3] >> b[4]) fr.feet.push_back(b);
            } else {
                ss >> fr.height >> fr.ground >> fr.feet_on >> fr.w >> fr.h >> fr.terrain;
                // the live layer stood on the run's ground: the checker's scene stands on it too
                scene.terrain = fr.terrain;
            }
            continue;
        }
        Row r{};
        std::istringstream rs(line);
        rs >> r.view >> r.frame >> r.t >> r.joint >> r.x >> r.y >> r.z >> r.sx >> r.sy;
        if (rs) rows[{r.view, r.frame}].joints.push_back(r);
    }
    CHECK(!rows.empty(), "the dump %s is empty", argv[2]);
    int feet_checked = 0, feet_on_terrain = 0, ground_failures = 0;
    for (int view = 1; view <= demo::VIEWS; ++view) {
        if (only && view != only) continue;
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
            CHECK(dark > 2000, "%s is blank (%zu drawn pixels)", name, dark);
            if (!prev.empty() && view != demo::POSE) {
                size_t diff = 0;
                for (size_t k = 0; k < img.size(); ++k) diff += img[k] != prev[k];
                CHECK(diff > 100, "%s does not differ from the frame before", name);
            }
            prev = img;
            const Frame& fr = rows[{view, f}];
            const auto& r = fr.joints;
            CHECK(r.size() == bones, "view %d frame %d: %zu joints dumped, the skeleton has %zu", view, f, r.size(), bones);
            if (r.size() != bones) continue;
            const double H = fr.height > 0 ? fr.height : 1.0;
            std::vector<pw_vec3> lib;
            CHECK(library_joints(scene, view, r[0].t, lib), "view %d: the library failed: %s", view,
                  posewarp::last_error().c_str());
            // framing: both figures inside, filling a fair part of the frame
            double lo = 1e30, hi = -1e30;
            int outside = 0;
            auto screen = [&](double sx, double sy) {
                outside += !(sx >= 0 && sx < w && sy >= 0 && sy < h);
                lo = std::min(lo, sy);
                hi = std::max(hi, sy);
            };
            for (const Row& j : r) screen(j.sx, j.sy);
            for (const auto& p : fr.walk) screen(p.first, p.second);
            CHECK(outside == 0, "framing: view %d frame %d: %d joints are outside the %dx%d frame", view, f, outside, w, h);
            CHECK(hi - lo >= 0.3 * h, "framing: view %d frame %d: the figures span %.0f of %d pixels (under 30 %%)", view,
                  f, hi - lo, h);
            for (const Row& j : r)
                if (lib.size() == bones) {
                    double d = std::fabs(j.x - lib[j.joint].x) + std::fabs(j.y - lib[j.joint].y) +
                               std::fabs(j.z - lib[j.joint].z);
                    CHECK(d < 1e-4 * std::max(1.0, H), "view %d frame %d joint %zu: the dumped position is %g from the library's",
                          view, f, j.joint, d);
                }
            // the HUD
            CHECK(!fr.text.empty(), "view %d frame %d: no text dumped", view, f);
            for (const auto& b : fr.text)
                CHECK(b[0] >= 0 && b[1] >= 0 && b[2] <= w && b[3] <= h,
                      "HUD: view %d frame %d: text box (%.0f, %.0f)-(%.0f, %.0f) leaves the %dx%d frame", view, f, b[0],
                      b[1], b[2], b[3], w, h);
            // ground contact in the live layer with the feet pass
            if (view == demo::LIVE && !fr.feet.empty()) {
                CHECK(fr.feet_on == 1, "ground contact: view 9 frame %d: the feet pass is off", f);
                for (const auto& ft : fr.feet) {
                    size_t l = size_t(ft[0]);
                    if (ft[1] == 0 || l >= scene.contacts.size() || !firmly_planted(scene, l, r[0].t)) continue;
                    ++feet_checked;
                    // on the engine's ground (T): the walk's height above the ground under the foot
                    ground_failures += std::fabs(ft[2] - ft[3] - ft[4]) > 0.02 * H;
                    CHECK(std::fabs(ft[2] - ft[3] - ft[4]) <= 0.02 * H,
                          "ground contact: view 9 frame %d leg %zu: the planted ankle is %.3g from the walk's over the "
                          "%s ground (figure %.3g tall)",
                          f, l, ft[2] - ft[3] - ft[4], demo::terrain_name(fr.terrain), H);
                    if (fr.terrain != demo::FLAT) ++feet_on_terrain;
                }
            }
        }
    }
    const bool live = !only || only == demo::LIVE;
    if (!scene.legs.empty() && live)
        CHECK(feet_checked > 0, "ground contact: no frame of view 9 has a foot firmly planted to check");
    if (scene.terrain != demo::FLAT && live) {
        int off_floor = 0;
        for (const auto& kv : rows)
            for (const auto& ft : kv.second.feet) off_floor += kv.first.first == demo::LIVE && std::fabs(ft[4]) > 1e-3;
        CHECK(feet_on_terrain > 0 && off_floor > 0,
              "ground contact: the %s ground: %d planted feet checked, %d feet off the walk's floor",
              demo::terrain_name(scene.terrain), feet_on_terrain, off_floor);
    }
    // foot skate: runs of firmly planted samples of one leg, drift from the run's first
    if (!scene.legs.empty() && scene.feet_on && live) {
        double H = rows.empty() ? 1.0 : rows.begin()->second.height;
        double worst = 0;
        int runs = 0;
        for (size_t l = 0; l < scene.legs.size(); ++l) {
            const Ankle* start = nullptr;
            float last = -1e9f;
            for (const Ankle& a : ankles) {
                if (a.leg != l) continue;
                if (!firmly_planted(scene, l, a.t)) {
                    start = nullptr;
                    continue;
                }
                if (!start || a.t - last > 1.5f / 60.0f) {
                    start = &a;
                    ++runs;
                }
                last = a.t;
                // (from the walk's own ankle: a planted foot rolls, and the pass's goes where the walk's goes)
                worst = std::max(worst, std::hypot((a.x - a.wx) - (start->x - start->wx), (a.z - a.wz) - (start->z - start->wz)));
            }
        }
        CHECK(!ankles.empty() && runs > 0, "foot skate: no planted ankle in the dump to measure");
        // (on a capture of the user's the bound is issue #25's, reported where
        // not met: holding a lock to its contact's end, the pass slides a foot
        // the pose takes out of the lowered hip's reach; docs/FEET.md)
        if (scene.builtin)
            CHECK(worst <= 0.005 * H,
                  "foot skate: a planted ankle drifts %.3g (%.2f %% of the figure's height) over %d contacts", worst,
                  100 * worst / H, runs);
        else if (worst > 0.005 * H)
            std::printf("demo_check: foot skate %.3g (%.2f %% of the figure's height) past 0.5 %%: issue #25's skate "
                        "bound, not met on this capture (docs/FEET.md)\n",
                        worst, 100 * worst / H);
        std::printf("demo_check: foot skate at most %.3g (%.3f %% of the figure's height) over %d contacts\n", worst,
                    100 * worst / H, runs);
    }
    // the gait (view 10): a planted ankle (the blend's contact weight 1) keeps
    // still in the world while the speed changes (three speeds over the span)
    if (scene.has_gait && scene.has_feet && (!only || only == demo::GAIT)) {
        double H = rows.empty() ? 1.0 : rows.begin()->second.height;
        double worst = 0;
        int runs = 0;
        for (size_t l = 0; l < scene.legs.size(); ++l) {
            const GaitAnkle* start = nullptr;
            for (const GaitAnkle& a : gait_ankles) {
                if (a.leg != l) continue;
                if (a.contact < 1.0) {
                    start = nullptr;
                    continue;
                }
                if (!start) {
                    start = &a;
                    ++runs;
                }
                worst = std::max(worst, std::hypot(a.x - start->x, a.z - start->z));
            }
        }
        CHECK(runs > 3, "gait: %d planted contacts in the dump (the gait's ankles missing?)", runs);
        CHECK(worst <= 0.003 * H, "gait: a planted ankle slides %.3g (%.2f %% of the figure's height) over %d contacts",
              worst, 100 * worst / H, runs);
        // (said again past the first 40 failures printed)
        if (worst > 0.003 * H) std::printf("demo_check: gait: a planted ankle slides %.3g\n", worst);
        std::printf("demo_check: gait: planted ankles slide at most %.3g (%.3f %% of the figure's height) over %d contacts\n",
                    worst, 100 * worst / H, runs);
    }
    // (the first 40 failures are printed: say how many were the feet's)
    if (ground_failures)
        std::printf("demo_check: ground contact: %d planted ankles off the walk's height over the %s ground\n",
                    ground_failures, demo::terrain_name(scene.terrain));
    std::printf("demo_check: %d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
