/* C11 tests of loading, saving, poses from frames and bone mapping through the
 * C ABI, on Debian's assimp-testmodels. Usage: test_c_io MODELS_DIR SCRATCH_DIR */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *models, *scratch;

static char *path(char *buf, size_t n, const char *dir, const char *rel) {
    snprintf(buf, n, "%s/%s", dir, rel);
    return buf;
}

static unsigned char *slurp(const char *p, size_t *len) {
    FILE *f = fopen(p, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    unsigned char *d = malloc((size_t)n);
    *len = fread(d, 1, (size_t)n, f);
    fclose(f);
    return d;
}

/* Rotation angle between unit quaternions, accurate for small angles:
 * |a - b| = 2 sin(theta / 4) with b in a's hemisphere. */
static double qangle(pw_quat a, pw_quat b) {
    double s = (a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w) < 0 ? -1.0 : 1.0;
    double dx = a.x - s * b.x, dy = a.y - s * b.y, dz = a.z - s * b.z, dw = a.w - s * b.w;
    double h = sqrt(dx * dx + dy * dy + dz * dz + dw * dw) / 2.0;
    return 4.0 * asin(h > 1.0 ? 1.0 : h);
}

static int last_error_has(const char *needle) {
    char m[1024];
    pw_last_error(m, sizeof m);
    return strstr(m, needle) != NULL;
}

static void test_bvh(void) {
    char p[1024], q[1024];
    pw_skeleton *skel = NULL;
    pw_clip *clip = NULL;
    CHECK(pw_bvh_load_file(path(p, sizeof p, models, "BVH/01_01.bvh"), &skel, &clip) == PW_OK);
    size_t n = 0, keys = 0;
    CHECK(pw_clip_bone_count(clip, &n) == PW_OK && n == 31);
    CHECK(pw_skeleton_bone_count(skel, &n) == PW_OK && n == 31);
    CHECK(pw_clip_key_count(clip, 0, &keys) == PW_OK && keys == 2752);
    char name[32];
    size_t needed = 0;
    CHECK(pw_skeleton_bone_name(skel, 0, name, sizeof name, &needed) == PW_OK && strcmp(name, "Hips") == 0 && needed == 5);

    /* the same bytes from memory */
    size_t len = 0;
    unsigned char *bytes = slurp(p, &len);
    CHECK(bytes != NULL);
    pw_skeleton *s2 = NULL;
    pw_clip *c2 = NULL;
    CHECK(pw_bvh_load_memory(bytes, len, "01_01 in memory", &s2, &c2) == PW_OK);
    pw_quat a, b;
    CHECK(pw_clip_rotation(clip, 7, 3.3f, &a) == PW_OK && pw_clip_rotation(c2, 7, 3.3f, &b) == PW_OK);
    CHECK(qangle(a, b) == 0.0);
    /* truncated: a parse error naming the buffer and the line */
    pw_skeleton *s3 = NULL;
    pw_clip *c3 = NULL;
    CHECK(pw_bvh_load_memory(bytes, len / 3, "cut.bvh", &s3, &c3) == PW_PARSE_ERROR);
    CHECK(last_error_has("cut.bvh: line") && s3 == NULL && c3 == NULL);
    free(bytes);
    CHECK(pw_bvh_load_file("/nonexistent/dir/walk.bvh", &s3, &c3) == PW_IO_ERROR);
    CHECK(last_error_has("/nonexistent/dir/walk.bvh"));
    CHECK(pw_bvh_load_file(NULL, &s3, &c3) == PW_NULL_POINTER);
    CHECK(pw_bvh_load_file(p, NULL, &c3) == PW_NULL_POINTER);
    CHECK(pw_bvh_load_memory(NULL, 10, NULL, &s3, &c3) == PW_NULL_POINTER);

    /* save two seconds at 120 Hz and load them back */
    pw_clip *part = NULL;
    CHECK(pw_clip_range(clip, 1.0f, 3.0f, &part) == PW_OK);
    CHECK(pw_bvh_save_clip(path(q, sizeof q, scratch, "part.bvh"), skel, part, 120.0f) == PW_OK);
    pw_skeleton *s4 = NULL;
    pw_clip *c4 = NULL;
    CHECK(pw_bvh_load_file(q, &s4, &c4) == PW_OK);
    CHECK(pw_clip_key_count(c4, 0, &keys) == PW_OK && keys == 241);
    double worst = 0;
    /* up to the last frame, not at it: pw_clip_rotation loops past the duration */
    for (int k = 0; k < 240; k += 5) {
        for (size_t bone = 0; bone < 31; bone++) {
            pw_clip_rotation(part, bone, k / 120.0f, &a);
            pw_clip_rotation(c4, bone, k / 120.0f, &b);
            double d = qangle(a, b);
            if (d > worst) worst = d;
        }
    }
    CHECK(worst < 1e-4);
    CHECK(pw_bvh_save_clip(path(q, sizeof q, "/nonexistent", "x.bvh"), skel, part, 120.0f) == PW_IO_ERROR);
    CHECK(pw_bvh_save_clip(q, skel, part, 0.0f) == PW_INVALID_SAMPLE_RATE);

    /* a pose from a frame of another capture, mapped by name, warps this one */
    pw_skeleton *so = NULL;
    pw_clip *co = NULL, *frame = NULL, *pose = NULL;
    CHECK(pw_bvh_load_file(path(p, sizeof p, models, "BVH/01_03.bvh"), &so, &co) == PW_OK);
    CHECK(pw_clip_pose_at(co, 20.0f, &frame) == PW_OK);
    CHECK(pw_clip_remap(frame, so, skel, &pose) == PW_OK);
    pw_clip *walk = NULL;
    CHECK(pw_clip_range(clip, 4.0f, 12.0f, &walk) == PW_OK);
    pw_warping *warp = NULL;
    CHECK(pw_warping_new(walk, pose, NULL, PW_MODE_CLEAN, &warp) == PW_OK);
    const pw_sample_window at30 = {2.0f, 6.0f, 30.0f};
    CHECK(pw_bvh_save_warping(path(q, sizeof q, scratch, "warp.bvh"), skel, warp, PW_SOURCE_BLENDED, &at30) == PW_OK);
    pw_skeleton *s5 = NULL;
    pw_clip *c5 = NULL;
    CHECK(pw_bvh_load_file(q, &s5, &c5) == PW_OK);
    CHECK(pw_clip_key_count(c5, 3, &keys) == PW_OK && keys == 121);
    CHECK(pw_bvh_save_warping(q, skel, warp, 7, &at30) == PW_INVALID_ARGUMENT);

    /* a skeleton with other names: the unmatched bones are listed */
    pw_skeleton *sb = NULL;
    pw_clip *cb = NULL, *bad = NULL;
    CHECK(pw_bvh_load_file(path(p, sizeof p, models, "BVH/Boxing_Toes.bvh"), &sb, &cb) == PW_OK);
    CHECK(pw_clip_remap(cb, sb, skel, &bad) == PW_UNMATCHED_BONES && bad == NULL);
    CHECK(last_error_has("LeftUpLeg"));
    CHECK(pw_clip_remap(clip, sb, skel, &bad) == PW_BONE_COUNT_MISMATCH);
    CHECK(pw_clip_pose_at(clip, NAN, &bad) == PW_NON_FINITE);
    CHECK(pw_clip_range(clip, 3.0f, 2.0f, &bad) == PW_INVALID_WINDOW);

    pw_warping_free(warp);
    pw_clip_free(walk);
    pw_clip_free(c5);
    pw_skeleton_free(s5);
    pw_clip_free(cb);
    pw_skeleton_free(sb);
    pw_clip_free(pose);
    pw_clip_free(frame);
    pw_clip_free(co);
    pw_skeleton_free(so);
    pw_clip_free(c4);
    pw_skeleton_free(s4);
    pw_clip_free(part);
    pw_clip_free(c2);
    pw_skeleton_free(s2);
    pw_clip_free(clip);
    pw_skeleton_free(skel);
}

static void test_gltf(void) {
    char p[1024];
    path(p, sizeof p, models, "glTF2/simple_skin/simple_skin.gltf");
    pw_skeleton *skel = NULL;
    pw_clip *clip = NULL;
    CHECK(pw_gltf_load_file(p, NULL, 0, &skel, &clip) == PW_OK);
    size_t n = 0, needed = 99;
    CHECK(pw_skeleton_bone_count(skel, &n) == PW_OK && n == 2);
    int32_t parent = 7;
    CHECK(pw_skeleton_parent(skel, 1, &parent) == PW_OK && parent == 0);
    pw_vec3 off;
    CHECK(pw_skeleton_rest_offset(skel, 0, &off) == PW_OK && off.y == 1.0f);
    CHECK(pw_gltf_animation_count(p, &n) == PW_OK && n == 1);
    char name[16] = "x";
    CHECK(pw_gltf_animation_name(p, 0, name, sizeof name, &needed) == PW_OK && needed == 1 && name[0] == 0);
    CHECK(pw_gltf_animation_name(p, 1, name, sizeof name, &needed) == PW_INDEX_OUT_OF_RANGE);
    pw_skeleton *s2 = NULL;
    pw_clip *c2 = NULL;
    CHECK(pw_gltf_load_file(p, "walk", 0, &s2, &c2) == PW_UNKNOWN_NAME);
    CHECK(pw_gltf_load_file(p, NULL, 3, &s2, &c2) == PW_INDEX_OUT_OF_RANGE);
    size_t len = 0;
    unsigned char *bytes = slurp(p, &len);
    CHECK(pw_gltf_load_memory(bytes, len, "skin in memory", NULL, 0, &s2, &c2) == PW_OK);
    pw_quat a, b;
    CHECK(pw_clip_rotation(clip, 1, 2.2f, &a) == PW_OK && pw_clip_rotation(c2, 1, 2.2f, &b) == PW_OK);
    CHECK(qangle(a, b) == 0.0);
    pw_skeleton *s3 = NULL;
    pw_clip *c3 = NULL;
    CHECK(pw_gltf_load_memory(bytes, len / 2, "half.gltf", NULL, 0, &s3, &c3) == PW_PARSE_ERROR);
    CHECK(last_error_has("half.gltf"));
    free(bytes);
    CHECK(pw_gltf_load_file(path(p, sizeof p, models, "glTF2/RecursiveNodes/RecursiveNodes.gltf"), NULL, 0, &s3, &c3) != PW_OK);
    CHECK(pw_gltf_animation_count("/nonexistent.gltf", &n) == PW_IO_ERROR);
    /* export: the built-in walk as .glb and .gltf, read back within 1e-4 rad */
    pw_skeleton *bs = NULL;
    pw_clip *walk = NULL, *w2 = NULL;
    pw_skeleton *s4 = NULL;
    CHECK(pw_skeleton_builtin(&bs) == PW_OK && pw_clip_builtin("walk", &walk) == PW_OK);
    const char *files[] = {"walk.glb", "walk.gltf"};
    for (int k = 0; k < 2; ++k) {
        char q[1024];
        CHECK(pw_gltf_save_clip(path(q, sizeof q, scratch, files[k]), bs, walk, 30.0f) == PW_OK);
        CHECK(pw_gltf_load_file(q, NULL, 0, &s4, &w2) == PW_OK);
        double worst = 0;
        for (size_t bone = 0; bone < 21; ++bone)
            for (int f = 0; f < 33; ++f) {
                pw_quat x, y;
                CHECK(pw_clip_rotation(walk, bone, (float)f / 30.0f, &x) == PW_OK &&
                      pw_clip_rotation(w2, bone, (float)f / 30.0f, &y) == PW_OK);
                double e = qangle(x, y);
                if (e > worst) worst = e;
            }
        CHECK(worst < 1e-4);
        pw_clip_free(w2);
        pw_skeleton_free(s4);
        w2 = NULL;
        s4 = NULL;
    }
    CHECK(pw_gltf_save_clip(path(p, sizeof p, scratch, "walk.dae"), bs, walk, 30.0f) == PW_INVALID_ARGUMENT);
    CHECK(last_error_has(".glb or .gltf"));
    pw_clip_free(walk);
    pw_skeleton_free(bs);
    pw_clip_free(c2);
    pw_skeleton_free(s2);
    pw_clip_free(clip);
    pw_skeleton_free(skel);
}

int main(int argc, char **argv) {
    if (argc != 3) {
        fprintf(stderr, "usage: %s MODELS_DIR SCRATCH_DIR\n", argv[0]);
        return 2;
    }
    models = argv[1];
    scratch = argv[2];
    char probe[1024];
    FILE *f = fopen(path(probe, sizeof probe, models, "BVH/01_01.bvh"), "rb");
    if (!f) {
        fprintf(stderr, "test_c_io: %s is missing: install Debian's assimp-testmodels\n", probe);
        return 1;
    }
    fclose(f);
    test_bvh();
    test_gltf();
    return check_summary("c_io");
}
