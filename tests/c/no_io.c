/* Compiled against posewarp.h with POSEWARP_NO_IO and linked against a
 * `--no-default-features` build: the functions that need no file format
 * (pose from frame, ranges, remapping) are there, the file ones are not. */
#include "check.h"

#if defined(POSEWARP_FEATURE_IO)
#error "POSEWARP_NO_IO must hide the file-format functions"
#endif
#if defined(EXPECT_NO_BVH)
/* Built once more with this defined: must fail to compile (no declaration). */
static pw_status uses_io(void) { return pw_bvh_load_file("x.bvh", NULL, NULL); }
#endif

int main(void) {
    pw_clip *walk = NULL, *pose = NULL, *part = NULL, *mapped = NULL;
    pw_skeleton *skel = NULL;
    pw_warping *w = NULL;
    CHECK(pw_clip_builtin("walk", &walk) == PW_OK);
    CHECK(pw_clip_pose_at(walk, 0.3f, &pose) == PW_OK);
    CHECK(pw_clip_range(walk, 0.0f, 0.5f, &part) == PW_OK);
    CHECK(pw_skeleton_builtin(&skel) == PW_OK);
    CHECK(pw_clip_remap(walk, skel, skel, &mapped) == PW_OK);
    CHECK(pw_warping_new(walk, pose, NULL, PW_MODE_CLEAN, &w) == PW_OK);
    pw_quat q;
    CHECK(pw_warping_rotation(w, PW_SOURCE_BLENDED, 13, 4.0f, &q) == PW_OK);
    pw_warping_free(w);
    pw_clip_free(mapped);
    pw_skeleton_free(skel);
    pw_clip_free(part);
    pw_clip_free(pose);
    pw_clip_free(walk);
    return check_summary("no_io");
}
