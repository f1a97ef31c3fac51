/* The default-mode reference for the ported Example1: the seven modes
 * straight from the C ABI, on the same clips and times, printed as
 * examples/instinct_example1.cpp prints them (tests/port/run.cmake compares).
 *
 *   example1_capi [--timewarp] [--walk builtin:NAME | FILE.bvh] [--range S,E]
 *                 [--pose builtin:NAME | FILE.bvh@TIME] [--frames N] [--fps F]
 */
#include <posewarp.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pw_clip* load(const char* spec, const char* range) {
    pw_clip* c = NULL;
    if (strncmp(spec, "builtin:", 8) == 0) return pw_clip_builtin(spec + 8, &c) == PW_OK ? c : NULL;
    pw_skeleton* s = NULL;
    if (pw_bvh_load_file(spec, &s, &c) != PW_OK) return NULL;
    pw_skeleton_free(s);
    if (range) {
        float a = 0, b = 0;
        pw_clip* r = NULL;
        int ok = sscanf(range, "%f,%f", &a, &b) == 2 && pw_clip_range(c, a, b, &r) == PW_OK;
        pw_clip_free(c);
        return ok ? r : NULL;
    }
    return c;
}

static void row(int mode, int f, float t, size_t bone, pw_status s, pw_quat q) {
    if (s != PW_OK)
        printf("%d %d %.6f %u FAIL %d\n", mode, f, (double)t, (unsigned)bone, (int)s);
    else
        printf("%d %d %.6f %u %.9g %.9g %.9g %.9g\n", mode, f, (double)t, (unsigned)bone, (double)q.x, (double)q.y,
               (double)q.z, (double)q.w);
}

int main(int argc, char** argv) {
    const char *walk_spec = "builtin:walk", *pose_spec = "builtin:stoop", *range = NULL;
    int frames = 0, time_warp = 0;
    float fps = 30.0f;
    for (int a = 1; a < argc; ++a) {
        int more = a + 1 < argc;
        if (!strcmp(argv[a], "--timewarp")) time_warp = 1;
        else if (!strcmp(argv[a], "--walk") && more) walk_spec = argv[++a];
        else if (!strcmp(argv[a], "--range") && more) range = argv[++a];
        else if (!strcmp(argv[a], "--pose") && more) pose_spec = argv[++a];
        else if (!strcmp(argv[a], "--frames") && more) frames = atoi(argv[++a]);
        else if (!strcmp(argv[a], "--fps") && more) fps = (float)atof(argv[++a]);
        else {
            fprintf(stderr, "example1_capi: unknown or incomplete argument %s\n", argv[a]);
            return 2;
        }
    }
    pw_clip* walk = load(walk_spec, range);
    pw_clip* pose = NULL;
    const char* at = strrchr(pose_spec, '@');
    if (strncmp(pose_spec, "builtin:", 8) == 0 || !at) {
        pose = load(pose_spec, NULL);
    } else {
        char path[4096];
        size_t n = (size_t)(at - pose_spec);
        if (n < sizeof path) {
            memcpy(path, pose_spec, n);
            path[n] = 0;
            pw_clip* file = load(path, NULL);
            if (file && pw_clip_pose_at(file, (float)atof(at + 1), &pose) != PW_OK) pose = NULL;
            pw_clip_free(file);
        }
    }
    pw_warp_config config = pw_warp_config_default(); /* clean, no smoothing */
    config.method = time_warp ? PW_METHOD_TIMEWARP_SHIFT : PW_METHOD_SHIFT;
    pw_warping* warp = NULL;
    size_t bones = 0;
    float length = 0;
    if (!walk || !pose || pw_warping_new(walk, pose, &config, PW_MODE_CLEAN, &warp) != PW_OK ||
        pw_clip_bone_count(walk, &bones) != PW_OK || pw_clip_duration(walk, &length) != PW_OK) {
        char msg[512];
        pw_last_error(msg, sizeof msg);
        fprintf(stderr, "example1_capi: %s\n", msg);
        return 1;
    }
    if (frames == 0) frames = (int)(length * fps * 1.25f) + 1;
    for (int mode = 1; mode <= 7; ++mode)
        for (int f = 0; f < frames; ++f) {
            float t = (float)f / fps;
            float local = length > 0 ? t - (float)(int)(t / length) * length : 0.0f;
            float warp_time = t > length && length > 0 ? t - (float)(short)(t / length) * length : t; /* setTime */
            int in_window = local >= 2.0f && local <= 6.0f;
            for (size_t b = 0; b < bones; ++b) {
                pw_quat q = {0, 0, 0, 1};
                pw_status s = PW_OK;
                switch (mode) {
                    case 1: s = pw_clip_rotation(walk, b, local, &q); break;
                    case 2: s = pw_warping_rotation(warp, PW_SOURCE_SAMPLED, b, warp_time, &q); break;
                    case 3: s = pw_warping_rotation(warp, PW_SOURCE_PASS_BAND, b, warp_time, &q); break;
                    case 4: s = pw_warping_low_pass_rotation(warp, b, 3, warp_time, &q); break;
                    case 5: s = pw_clip_rotation(pose, b, 0.0f, &q); break;
                    case 6:
                        s = in_window ? pw_warping_rotation(warp, PW_SOURCE_WARPED, b, warp_time, &q)
                                      : pw_clip_rotation(walk, b, local, &q);
                        break;
                    case 7:
                        s = in_window ? pw_warping_rotation(warp, PW_SOURCE_BLENDED, b, local, &q)
                                      : pw_clip_rotation(walk, b, local, &q);
                        break;
                }
                row(mode, f, t, b, s, q);
            }
        }
    pw_warping_free(warp);
    pw_clip_free(walk);
    pw_clip_free(pose);
    return 0;
}
