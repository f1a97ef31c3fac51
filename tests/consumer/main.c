/* Built against the installed package: warps the built-in walk onto a pose. */
#include <posewarp.h>
#include <stdio.h>
#include <string.h>

int main(void) {
    pw_clip *walk = NULL, *pose = NULL;
    pw_warping *warp = NULL;
    pw_quat q;
    int ok = pw_clip_builtin("walk", &walk) == PW_OK && pw_clip_builtin("crouch", &pose) == PW_OK &&
             pw_warping_new(walk, pose, NULL, PW_MODE_CLEAN, &warp) == PW_OK &&
             pw_warping_rotation(warp, PW_SOURCE_BLENDED, 14, 4.0f, &q) == PW_OK;
    if (!ok) {
        char msg[256];
        pw_last_error(msg, sizeof msg);
        fprintf(stderr, "consumer: %s\n", msg);
    } else {
        printf("posewarp %s: calf_l at 4.0 s = (%f, %f, %f, %f)\n", pw_version(), q.x, q.y, q.z, q.w);
    }
    pw_warping_free(warp);
    pw_clip_free(pose);
    pw_clip_free(walk);
    return ok && strcmp(pw_version(), "0.2.0") == 0 ? 0 : 1;
}
