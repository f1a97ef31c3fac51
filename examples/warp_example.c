/* Warps the built-in walk onto each built-in pose and prints what it did:
 * per pose, how far the warp moved a few bones from the walk, and the warp's
 * weight and one bone's pitch over the schedule (walk -> warp -> walk). */
#include "posewarp.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

static void fail(const char *what) {
    char msg[512];
    pw_last_error(msg, sizeof msg);
    fprintf(stderr, "warp_example: %s failed: %s\n", what, msg);
    exit(1);
}

static double now_us(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec * 1e6 + ts.tv_nsec / 1e3;
}

static double angle_deg(pw_quat a, pw_quat b) {
    double d = fabs((double)a.x * b.x + (double)a.y * b.y + (double)a.z * b.z + (double)a.w * b.w);
    return d >= 1.0 ? 0.0 : 2.0 * acos(d) * 180.0 / 3.14159265358979;
}

int main(void) {
    static const char *poses[] = {"stoop", "crouch", "arms_raised", "sad", "enthusiastic"};
    pw_clip *walk = NULL;
    pw_skeleton *skel = NULL;
    if (pw_clip_builtin("walk", &walk) != PW_OK) fail("pw_clip_builtin(walk)");
    if (pw_skeleton_builtin(&skel) != PW_OK) fail("pw_skeleton_builtin");
    size_t bones = 0;
    pw_clip_bone_count(walk, &bones);
    pw_warp_config cfg = pw_warp_config_default();
    printf("posewarp %s: built-in walk (%zu bones), window %.1f..%.1f s at %.0f Hz, schedule %.1f/%.1f/%.1f/%.1f s\n\n",
           pw_version(), bones, cfg.window.start, cfg.window.end, cfg.window.rate, cfg.schedule.walk1,
           cfg.schedule.blend1, cfg.schedule.warp, cfg.schedule.blend2);

    const char *show[] = {"spine", "chest", "head", "upperarm_l", "thigh_l", "calf_l"};
    for (size_t p = 0; p < sizeof poses / sizeof *poses; p++) {
        pw_clip *pose = NULL;
        pw_warping *warp = NULL;
        if (pw_clip_builtin(poses[p], &pose) != PW_OK) fail("pw_clip_builtin(pose)");
        double t0 = now_us();
        if (pw_warping_new(walk, pose, &cfg, PW_MODE_CLEAN, &warp) != PW_OK) fail("pw_warping_new");
        double built = now_us() - t0;
        printf("%-13s built in %6.1f us; at t = 4.0 s (full warp), rotation away from the walk:\n", poses[p], built);
        for (size_t k = 0; k < sizeof show / sizeof *show; k++) {
            size_t b = 0;
            if (pw_skeleton_find_bone(skel, show[k], &b) != PW_OK) fail("pw_skeleton_find_bone");
            pw_quat w, q;
            pw_clip_rotation(walk, b, 4.0f, &w);
            pw_warping_rotation(warp, PW_SOURCE_BLENDED, b, 4.0f, &q);
            printf("    %-11s %6.1f deg\n", show[k], angle_deg(w, q));
        }
        if (p == 0) {
            size_t spine = 1;
            printf("  the spine over the schedule (weight: 0 walk, 1 warp):\n");
            for (float t = 1.5f; t <= 6.51f; t += 0.5f) {
                float weight;
                pw_quat w, q;
                pw_warping_weight(warp, t, &weight);
                pw_clip_rotation(walk, spine, t, &w);
                pw_warping_rotation(warp, PW_SOURCE_BLENDED, spine, t, &q);
                printf("    t = %.1f s  weight %.2f  spine bent %5.1f deg from the walk\n", t, weight, angle_deg(w, q));
            }
        }
        printf("\n");
        pw_warping_free(warp);
        pw_clip_free(pose);
    }
    pw_skeleton_free(skel);
    pw_clip_free(walk);
    return 0;
}
