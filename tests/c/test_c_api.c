/* C11 tests of the C ABI: the happy path, and every bad input of the issue's
 * table returning its documented status with a message, with out-params untouched. */
#include "check.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* Two pw_foot_locks field by field (the struct has padding after `contact`). */
static int same_locks(const pw_foot_locks* a, const pw_foot_locks* b) {
    return a->held == b->held && memcmp(a->contact, b->contact, sizeof a->contact) == 0 &&
           memcmp(a->lap, b->lap, sizeof a->lap) == 0 && memcmp(a->offset, b->offset, sizeof a->offset) == 0 &&
           memcmp(a->turns, b->turns, sizeof a->turns) == 0 && memcmp(a->extra, b->extra, sizeof a->extra) == 0;
}

static pw_quat qid(void) {
    pw_quat q = {0.0f, 0.0f, 0.0f, 1.0f};
    return q;
}

static float qangle(pw_quat a, pw_quat b) {
    float d = fabsf(a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w);
    return d >= 1.0f ? 0.0f : 2.0f * acosf(d);
}

/* The length out-parameter of the list pattern (out, count, &needed). */
static size_t needed;

static void test_versions_and_defaults(void) {
    char expect[32];
    snprintf(expect, sizeof expect, "%d.%d.%d", PW_VERSION_MAJOR, PW_VERSION_MINOR, PW_VERSION_PATCH);
    CHECK(strcmp(pw_version(), expect) == 0);
    pw_warp_config c = pw_warp_config_default();
    CHECK(c.window.start == 2.0f && c.window.end == 6.0f && c.window.rate == 15.0f);
    CHECK(c.schedule.walk1 == 2.0f && c.schedule.blend1 == 3.5f && c.schedule.warp == 4.5f &&
          c.schedule.blend2 == 6.0f);
    CHECK(strcmp(pw_status_name(PW_BUFFER_TOO_SMALL), "PW_BUFFER_TOO_SMALL") == 0);
    CHECK(strcmp(pw_status_name(PW_LEGACY_OUT_OF_BOUNDS), "PW_LEGACY_OUT_OF_BOUNDS") == 0);
    CHECK(strcmp(pw_status_name(12345), "PW_UNKNOWN_STATUS") == 0);
}

static void test_happy_path(void) {
    pw_clip *walk = NULL, *pose = NULL;
    pw_warping *w = NULL;
    CHECK(pw_clip_builtin("walk", &walk) == PW_OK);
    CHECK(pw_clip_builtin("stoop", &pose) == PW_OK);
    size_t n = 0;
    CHECK(pw_clip_bone_count(walk, &n) == PW_OK && n == 21);
    float dur = 0;
    CHECK(pw_clip_duration(walk, &dur) == PW_OK && fabsf(dur - 1.1f) < 1e-6f);
    CHECK(pw_warping_new(walk, pose, NULL, PW_MODE_CLEAN, &w) == PW_OK && w != NULL);

    /* the clips may go: the warping keeps its own copy */
    pw_quat before;
    CHECK(pw_warping_rotation(w, PW_SOURCE_BLENDED, 1, 4.0f, &before) == PW_OK);
    pw_clip_free(pose);
    pose = NULL;

    pw_quat all[21], one;
    CHECK(pw_warping_rotations(w, PW_SOURCE_BLENDED, 4.0f, all, 21) == PW_OK);
    CHECK(pw_warping_rotation(w, PW_SOURCE_BLENDED, 1, 4.0f, &one) == PW_OK);
    CHECK(qangle(all[1], one) < 1e-6f && qangle(before, one) < 1e-6f);

    /* outside the schedule: the walk */
    pw_quat wq, bq;
    CHECK(pw_clip_rotation(walk, 13, 7.3f, &wq) == PW_OK);
    CHECK(pw_warping_rotation(w, PW_SOURCE_BLENDED, 13, 7.3f, &bq) == PW_OK);
    CHECK(qangle(wq, bq) < 1e-6f);
    /* inside it, the warp: the stooped spine differs from the walk's */
    CHECK(pw_clip_rotation(walk, 1, 4.0f, &wq) == PW_OK);
    CHECK(qangle(wq, one) > 0.4f);

    float weight = -1;
    CHECK(pw_warping_weight(w, 2.75f, &weight) == PW_OK && fabsf(weight - 0.5f) < 1e-6f);

    pw_vec3 p, ps[21];
    CHECK(pw_warping_position(w, PW_SOURCE_BLENDED, 0, 3.0f, &p) == PW_OK && p.y > 0.8f);
    CHECK(pw_warping_positions(w, PW_SOURCE_SAMPLED, 3.0f, ps, 21) == PW_OK);

    pw_euler e;
    CHECK(pw_warping_pose_euler(w, 1, &e) == PW_OK && fabsf(e.pitch - 0.5236f) < 1e-3f);

    /* morph data: the sampled walk and the result */
    pw_morph_data *src = NULL, *res = NULL;
    CHECK(pw_warping_morph_data(w, PW_MORPH_SOURCE, &src) == PW_OK);
    CHECK(pw_warping_morph_data(w, PW_MORPH_RESULT, &res) == PW_OK);
    size_t s = 0;
    CHECK(pw_morph_data_sample_count(res, &s) == PW_OK && s == 61);
    float times[61], a[61], b[61];
    CHECK(pw_morph_data_sample_times(res, times, 61, &needed) == PW_OK && needed == 61);
    needed = 0; /* the length alone: NULL and 0 */
    CHECK(pw_morph_data_sample_times(res, NULL, 0, &needed) == PW_OK && needed == 61);
    CHECK(fabsf(times[0] - 2.0f) < 1e-6f && fabsf(times[60] - 6.0f) < 1e-5f);
    CHECK(pw_morph_data_signal(src, 1, PW_CHANNEL_PITCH, a, 61, &needed) == PW_OK);
    CHECK(pw_morph_data_signal(res, 1, PW_CHANNEL_PITCH, b, 61, &needed) == PW_OK);
    double mean = 0;
    for (int i = 0; i < 61; i++) mean += b[i] / 61.0;
    CHECK(fabs(mean - e.pitch) < 1e-4);
    for (int i = 1; i < 61; i++) CHECK(fabsf((b[i] - a[i]) - (b[0] - a[0])) < 1e-4f);
    pw_quat mq;
    CHECK(pw_morph_data_rotation(res, 1, 30, &mq) == PW_OK);
    pw_morph_data *own = NULL;
    pw_sample_window win = {0.0f, 1.1f, 30.0f};
    CHECK(pw_morph_data_new(walk, &win, PW_MODE_CLEAN, &own) == PW_OK);
    CHECK(pw_morph_data_sample_count(own, &s) == PW_OK && s == 34);
    pw_sample_window got;
    CHECK(pw_morph_data_window(own, &got) == PW_OK && got.rate == 30.0f);

    pw_morph_data_free(own);
    pw_morph_data_free(res);
    pw_morph_data_free(src);
    pw_warping_free(w);
    pw_clip_free(walk);
}

static void test_clip_from_arrays(void) {
    pw_rotation_key rk[3] = {{0.0f, {0, 0, 0, 1}}, {0.5f, {0.0f, 0.0f, 0.7071068f, 0.7071068f}}, {1.0f, {0, 0, 0, 2}}};
    pw_position_key pk[2] = {{0.0f, {0, 1, 0}}, {1.0f, {2, 1, 0}}};
    pw_track t[2] = {{rk, 3, pk, 2}, {rk, 1, NULL, 0}};
    pw_clip *c = NULL;
    CHECK(pw_clip_new(t, 2, &c) == PW_OK);
    pw_vec3 p;
    CHECK(pw_clip_position(c, 0, 0.25f, &p) == PW_OK && fabsf(p.x - 0.5f) < 1e-6f);
    bool has = false;
    CHECK(pw_clip_has_positions(c, 0, &has) == PW_OK && has);
    CHECK(pw_clip_has_positions(c, 1, &has) == PW_OK && !has);
    pw_quat q;
    CHECK(pw_clip_rotation(c, 0, 1.0f, &q) == PW_OK && fabsf(q.w - 1.0f) < 1e-6f); /* normalised */
    pw_quat both[2];
    CHECK(pw_clip_rotations(c, 0.5f, both, 2) == PW_OK && fabsf(both[0].z - 0.7071068f) < 1e-5f);
    pw_clip_free(c);

    pw_quat pose_q[2] = {{0, 0, 0, 1}, {0, 1, 0, 0}};
    CHECK(pw_clip_new_pose(pose_q, 2, &c) == PW_OK);
    CHECK(pw_clip_duration(c, &p.x) == PW_OK && p.x == 0.0f);
    pw_clip_free(c);
}

static void test_bad_input(void) {
    pw_clip *walk = NULL, *pose = NULL, *small = NULL;
    pw_warping *w = NULL;
    pw_clip_builtin("walk", &walk);
    pw_clip_builtin("crouch", &pose);
    pw_warping_new(walk, pose, NULL, PW_MODE_CLEAN, &w);
    pw_quat q = qid(), sentinel = {9, 9, 9, 9};
    pw_quat buf[21];
    size_t n = 777;

    /* NULL handles and NULL out-pointers */
    EXPECT_STATUS(pw_clip_bone_count(NULL, &n), PW_NULL_POINTER, "pw_clip_bone_count");
    CHECK(n == 777);
    EXPECT_STATUS(pw_clip_bone_count(walk, NULL), PW_NULL_POINTER, "pw_clip_bone_count");
    EXPECT_STATUS(pw_clip_builtin(NULL, &small), PW_NULL_POINTER, "pw_clip_builtin");
    EXPECT_STATUS(pw_clip_builtin("walk", NULL), PW_NULL_POINTER, "pw_clip_builtin");
    EXPECT_STATUS(pw_warping_new(NULL, pose, NULL, PW_MODE_CLEAN, &w), PW_NULL_POINTER, "pw_warping_new");
    EXPECT_STATUS(pw_warping_new(walk, NULL, NULL, PW_MODE_CLEAN, &w), PW_NULL_POINTER, "pw_warping_new");
    EXPECT_STATUS(pw_warping_new(walk, pose, NULL, PW_MODE_CLEAN, NULL), PW_NULL_POINTER, "pw_warping_new");
    q = sentinel;
    EXPECT_STATUS(pw_warping_rotation(NULL, PW_SOURCE_BLENDED, 0, 3.0f, &q), PW_NULL_POINTER, "pw_warping_rotation");
    CHECK(q.x == 9 && q.w == 9);
    EXPECT_STATUS(pw_warping_rotation(w, PW_SOURCE_BLENDED, 0, 3.0f, NULL), PW_NULL_POINTER, "pw_warping_rotation");
    EXPECT_STATUS(pw_warping_rotations(w, PW_SOURCE_BLENDED, 3.0f, NULL, 21), PW_NULL_POINTER, "pw_warping_rotations");
    EXPECT_STATUS(pw_morph_data_sample_count(NULL, &n), PW_NULL_POINTER, "pw_morph_data_sample_count");
    EXPECT_STATUS(pw_skeleton_bone_count(NULL, &n), PW_NULL_POINTER, "pw_skeleton_bone_count");
    EXPECT_STATUS(pw_clip_new(NULL, 3, &small), PW_NULL_POINTER, "pw_clip_new");

    /* *_free(NULL) is a no-op */
    pw_clip_free(NULL);
    pw_warping_free(NULL);
    pw_morph_data_free(NULL);
    pw_skeleton_free(NULL);
    passed++;

    /* walk and pose with different bone counts */
    pw_quat three[3] = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
    CHECK(pw_clip_new_pose(three, 3, &small) == PW_OK);
    pw_warping *bad = NULL;
    EXPECT_STATUS(pw_warping_new(walk, small, NULL, PW_MODE_CLEAN, &bad), PW_BONE_COUNT_MISMATCH, "pw_warping_new");
    CHECK(bad == NULL);
    pw_clip_free(small);
    small = NULL;

    /* zero bones; a track with no keys */
    pw_rotation_key rk[3] = {{0.0f, {0, 0, 0, 1}}, {0.5f, {0, 0, 0, 1}}, {0.25f, {0, 0, 0, 1}}};
    pw_track t = {rk, 2, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&t, 0, &small), PW_NO_BONES, "pw_clip_new");
    EXPECT_STATUS(pw_clip_new_pose(three, 0, &small), PW_NO_BONES, "pw_clip_new_pose");
    pw_track empty = {rk, 0, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&empty, 1, &small), PW_EMPTY_TRACK, "pw_clip_new");
    pw_track nullkeys = {NULL, 2, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&nullkeys, 1, &small), PW_NULL_POINTER, "pw_clip_new");

    /* unsorted or duplicate key times */
    pw_track unsorted = {rk, 3, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&unsorted, 1, &small), PW_UNSORTED_KEYS, "pw_clip_new");
    pw_rotation_key dup[2] = {{0.5f, {0, 0, 0, 1}}, {0.5f, {0, 0, 0, 1}}};
    pw_track duplicate = {dup, 2, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&duplicate, 1, &small), PW_UNSORTED_KEYS, "pw_clip_new");
    pw_position_key pdup[2] = {{0.0f, {0, 0, 0}}, {0.0f, {1, 0, 0}}};
    pw_track pos_dup = {rk, 1, pdup, 2};
    EXPECT_STATUS(pw_clip_new(&pos_dup, 1, &small), PW_UNSORTED_KEYS, "pw_clip_new");

    /* NaN or infinite keys, times or config values; zero quaternions */
    pw_rotation_key nan_key[1] = {{0.0f, {NAN, 0, 0, 1}}};
    pw_track tn = {nan_key, 1, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&tn, 1, &small), PW_NON_FINITE, "pw_clip_new");
    pw_rotation_key inf_time[1] = {{INFINITY, {0, 0, 0, 1}}};
    pw_track ti = {inf_time, 1, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&ti, 1, &small), PW_NON_FINITE, "pw_clip_new");
    pw_position_key nan_pos[1] = {{0.0f, {0, NAN, 0}}};
    pw_track tp = {rk, 1, nan_pos, 1};
    EXPECT_STATUS(pw_clip_new(&tp, 1, &small), PW_NON_FINITE, "pw_clip_new");
    pw_rotation_key zero[1] = {{0.0f, {0, 0, 0, 0}}};
    pw_track tz = {zero, 1, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&tz, 1, &small), PW_ZERO_QUATERNION, "pw_clip_new");
    pw_rotation_key neg[1] = {{-1.0f, {0, 0, 0, 1}}};
    pw_track tneg = {neg, 1, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&tneg, 1, &small), PW_INVALID_ARGUMENT, "pw_clip_new");
    EXPECT_STATUS(pw_warping_rotation(w, PW_SOURCE_WARPED, 0, NAN, &q), PW_NON_FINITE, "pw_warping_rotation");
    EXPECT_STATUS(pw_clip_rotation(walk, 0, INFINITY, &q), PW_NON_FINITE, "pw_clip_rotation");
    CHECK(small == NULL);

    pw_warp_config c = pw_warp_config_default();
    c.schedule.blend1 = NAN;
    EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_NON_FINITE, "pw_warping_new");
    c = pw_warp_config_default();
    c.window.end = INFINITY;
    EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_NON_FINITE, "pw_warping_new");

    /* a sample rate of zero, negative or absurd (above 1 kHz) */
    float rates[4] = {0.0f, -15.0f, 1000.5f, 1e9f};
    for (int i = 0; i < 4; i++) {
        c = pw_warp_config_default();
        c.window.rate = rates[i];
        EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_INVALID_SAMPLE_RATE, "pw_warping_new");
    }
    /* a window whose end is not after its start */
    c = pw_warp_config_default();
    c.window.end = c.window.start;
    EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_INVALID_WINDOW, "pw_warping_new");
    c.window.end = 1.0f;
    EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_INVALID_WINDOW, "pw_warping_new");
    pw_sample_window win = {3.0f, 2.0f, 15.0f};
    pw_morph_data *md = NULL;
    EXPECT_STATUS(pw_morph_data_new(walk, &win, PW_MODE_CLEAN, &md), PW_INVALID_WINDOW, "pw_morph_data_new");
    /* an absurd window: an hour at 1 kHz */
    c = pw_warp_config_default();
    c.window.start = 0.0f;
    c.window.end = 3600.0f;
    c.window.rate = 1000.0f;
    EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_TOO_LARGE, "pw_warping_new");
    /* schedule times out of order, or outside the window */
    c = pw_warp_config_default();
    c.schedule.warp = 3.0f;
    EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_INVALID_SCHEDULE, "pw_warping_new");
    c = pw_warp_config_default();
    c.schedule.blend2 = 9.0f;
    EXPECT_STATUS(pw_warping_new(walk, pose, &c, PW_MODE_CLEAN, &bad), PW_INVALID_SCHEDULE, "pw_warping_new");
    CHECK(bad == NULL);

    /* a bone index out of range; bad enum values */
    q = sentinel;
    EXPECT_STATUS(pw_warping_rotation(w, PW_SOURCE_BLENDED, 21, 3.0f, &q), PW_INDEX_OUT_OF_RANGE, "pw_warping_rotation");
    CHECK(q.x == 9);
    EXPECT_STATUS(pw_clip_rotation(walk, (size_t)-1, 0.0f, &q), PW_INDEX_OUT_OF_RANGE, "pw_clip_rotation");
    EXPECT_STATUS(pw_warping_rotation(w, 4, 0, 3.0f, &q), PW_INVALID_ARGUMENT, "pw_warping_rotation");
    EXPECT_STATUS(pw_warping_rotation(w, 0xFFFFFFFFu, 0, 3.0f, &q), PW_INVALID_ARGUMENT, "pw_warping_rotation");
    EXPECT_STATUS(pw_warping_morph_data(w, 2, &md), PW_INVALID_ARGUMENT, "pw_warping_morph_data");
    CHECK(pw_warping_morph_data(w, PW_MORPH_RESULT, &md) == PW_OK);
    float sig[61];
    EXPECT_STATUS(pw_morph_data_signal(md, 0, 3, sig, 61, &needed), PW_INVALID_ARGUMENT, "pw_morph_data_signal");
    EXPECT_STATUS(pw_morph_data_signal(md, 21, 0, sig, 61, &needed), PW_INDEX_OUT_OF_RANGE, "pw_morph_data_signal");
    EXPECT_STATUS(pw_morph_data_rotation(md, 0, 61, &q), PW_INDEX_OUT_OF_RANGE, "pw_morph_data_rotation");

    /* an output buffer shorter than the bone count */
    buf[20] = sentinel;
    EXPECT_STATUS(pw_warping_rotations(w, PW_SOURCE_BLENDED, 3.0f, buf, 20), PW_BUFFER_TOO_SMALL, "pw_warping_rotations");
    CHECK(buf[20].x == 9);
    EXPECT_STATUS(pw_clip_rotations(walk, 3.0f, buf, 20), PW_BUFFER_TOO_SMALL, "pw_clip_rotations");
    EXPECT_STATUS(pw_morph_data_signal(md, 0, 0, sig, 60, &needed), PW_BUFFER_TOO_SMALL, "pw_morph_data_signal");
    EXPECT_STATUS(pw_morph_data_sample_times(md, sig, 0, &needed), PW_BUFFER_TOO_SMALL, "pw_morph_data_sample_times");
    pw_vec3 pbuf[21];
    EXPECT_STATUS(pw_warping_positions(w, PW_SOURCE_BLENDED, 3.0f, pbuf, 2), PW_BUFFER_TOO_SMALL, "pw_warping_positions");

    /* absurd sizes are refused before anything is read */
    EXPECT_STATUS(pw_clip_new(&t, (size_t)1 << 40, &small), PW_TOO_LARGE, "pw_clip_new");
    pw_track huge = {rk, (size_t)1 << 40, NULL, 0};
    EXPECT_STATUS(pw_clip_new(&huge, 1, &small), PW_TOO_LARGE, "pw_clip_new");

    /* unknown names */
    EXPECT_STATUS(pw_clip_builtin("moonwalk", &small), PW_UNKNOWN_NAME, "pw_clip_builtin");
    CHECK(small == NULL);

    /* the message can be measured, then read whole */
    size_t len = pw_last_error(NULL, 0);
    char big[256];
    CHECK(len > 0 && pw_last_error(big, sizeof big) == len && strlen(big) == len);
    CHECK(strstr(big, "moonwalk") != NULL);

    pw_morph_data_free(md);
    pw_warping_free(w);
    pw_clip_free(pose);
    pw_clip_free(walk);
}

static void test_filter(void) {
    pw_clip *walk = NULL, *pose = NULL;
    pw_warping *w = NULL;
    pw_clip_builtin("walk", &walk);
    pw_clip_builtin("sad", &pose);
    CHECK(pw_warping_new(walk, pose, NULL, PW_MODE_CLEAN, &w) == PW_OK);
    size_t bands = 0;
    CHECK(pw_warping_band_count(w, &bands) == PW_OK && bands == 5);
    pw_quat a, b;
    /* unit gains: the pass band is the sampled walk */
    CHECK(pw_warping_rotation(w, PW_SOURCE_PASS_BAND, 13, 3.3f, &a) == PW_OK);
    CHECK(pw_warping_rotation(w, PW_SOURCE_SAMPLED, 13, 3.3f, &b) == PW_OK);
    CHECK(qangle(a, b) < 1e-3f);
    float gains[5] = {1, 1, 1, 1, 0};
    pw_warping *wg = NULL;
    CHECK(pw_warping_with_band_gains(w, gains, 5, &wg) == PW_OK);
    CHECK(pw_warping_rotation(wg, PW_SOURCE_PASS_BAND, 13, 3.3f, &a) == PW_OK && qangle(a, b) > 0.05f);
    /* the original handle is unchanged: handles are immutable */
    pw_quat a0;
    CHECK(pw_warping_rotation(w, PW_SOURCE_PASS_BAND, 13, 3.3f, &a0) == PW_OK && qangle(a0, b) < 1e-3f);
    CHECK(pw_warping_low_pass_rotation(wg, 13, 0, 3.3f, &a) == PW_OK && qangle(a, b) < 1e-3f);
    /* bad gains, counts, bands: nothing is made */
    pw_warping *none = NULL;
    float bad[5] = {1, NAN, 1, 1, 1};
    EXPECT_STATUS(pw_warping_with_band_gains(w, bad, 5, &none), PW_NON_FINITE, "pw_warping_with_band_gains");
    bad[1] = INFINITY;
    EXPECT_STATUS(pw_warping_with_band_gains(w, bad, 5, &none), PW_NON_FINITE, "pw_warping_with_band_gains");
    EXPECT_STATUS(pw_warping_with_band_gains(w, gains, 4, &none), PW_GAIN_COUNT_MISMATCH, "pw_warping_with_band_gains");
    EXPECT_STATUS(pw_warping_with_band_gains(NULL, gains, 5, &none), PW_NULL_POINTER, "pw_warping_with_band_gains");
    EXPECT_STATUS(pw_warping_with_band_gains(w, NULL, 5, &none), PW_NULL_POINTER, "pw_warping_with_band_gains");
    CHECK(none == NULL);
    pw_warping_free(wg);
    EXPECT_STATUS(pw_warping_low_pass_rotation(w, 13, 5, 3.3f, &a), PW_INDEX_OUT_OF_RANGE, "pw_warping_low_pass_rotation");

    /* morph data: bands, signals, bake */
    pw_morph_data *md = NULL;
    CHECK(pw_morph_data_new(walk, NULL, PW_MODE_CLEAN, &md) == PW_OK);
    CHECK(pw_morph_data_band_count(md, &bands) == PW_OK && bands == 5);
    float sig[61], sum[61], orig[61];
    for (int i = 0; i < 61; i++) sum[i] = 0;
    for (size_t k = 0; k < bands; k++) {
        CHECK(pw_morph_data_band_signal(md, 13, k, PW_CHANNEL_PITCH, sig, 61, &needed) == PW_OK);
        for (int i = 0; i < 61; i++) sum[i] += sig[i];
    }
    CHECK(pw_morph_data_signal(md, 13, PW_CHANNEL_PITCH, orig, 61, &needed) == PW_OK);
    float worst = 0;
    for (int i = 0; i < 61; i++) worst = fmaxf(worst, fabsf(sum[i] - orig[i]));
    CHECK(worst < 1e-6f); /* the bands sum back to the signal */
    CHECK(pw_morph_data_low_pass_signal(md, 13, 0, PW_CHANNEL_PITCH, sig, 61, &needed) == PW_OK && sig[7] == orig[7]);
    EXPECT_STATUS(pw_morph_data_band_signal(md, 13, 5, 0, sig, 61, &needed), PW_INDEX_OUT_OF_RANGE, "pw_morph_data_band_signal");
    EXPECT_STATUS(pw_morph_data_band_signal(md, 13, 0, 0, sig, 60, &needed), PW_BUFFER_TOO_SMALL, "pw_morph_data_band_signal");
    float g2[5] = {0.5f, 2, 1, 1, 1};
    pw_morph_data *mg = NULL;
    CHECK(pw_morph_data_with_band_gains(md, g2, 5, &mg) == PW_OK);
    CHECK(pw_morph_data_pass_band_rotation(mg, 13, 4.0f, &a) == PW_OK);
    CHECK(pw_morph_data_low_pass_rotation(mg, 13, 2, 4.0f, &b) == PW_OK);
    pw_clip *baked = NULL;
    CHECK(pw_morph_data_bake(mg, &baked) == PW_OK);
    pw_morph_data_free(mg);
    float dur = 0;
    CHECK(pw_clip_duration(baked, &dur) == PW_OK && fabsf(dur - 4.0f) < 1e-5f);
    pw_quat c;
    CHECK(pw_clip_rotation(baked, 13, 2.0f, &c) == PW_OK && qangle(a, c) < 1e-3f); /* t 4.0 in the window is 2.0 baked */
    pw_clip_free(baked);
    pw_morph_data_free(md);

    /* the equaliser on a clip, and windows too short to filter */
    pw_clip *eq = NULL;
    CHECK(pw_clip_equalise(walk, NULL, g2, 5, PW_MODE_LEGACY, &eq) == PW_OK);
    pw_clip_free(eq);
    eq = NULL;
    EXPECT_STATUS(pw_clip_equalise(walk, NULL, g2, 3, PW_MODE_CLEAN, &eq), PW_GAIN_COUNT_MISMATCH, "pw_clip_equalise");
    EXPECT_STATUS(pw_clip_equalise(walk, NULL, g2, 5, 7, &eq), PW_INVALID_ARGUMENT, "pw_clip_equalise");
    pw_sample_window tiny = {0.0f, 0.2f, 15.0f};
    EXPECT_STATUS(pw_clip_equalise(walk, &tiny, g2, 2, PW_MODE_CLEAN, &eq), PW_WINDOW_TOO_SHORT, "pw_clip_equalise");
    CHECK(eq == NULL);
    CHECK(pw_morph_data_new(walk, &tiny, PW_MODE_CLEAN, &md) == PW_OK);
    CHECK(pw_morph_data_band_count(md, &bands) == PW_OK && bands == 0);
    EXPECT_STATUS(pw_morph_data_pass_band_rotation(md, 0, 0.1f, &a), PW_WINDOW_TOO_SHORT, "pw_morph_data_pass_band_rotation");
    EXPECT_STATUS(pw_morph_data_with_band_gains(md, g2, 0, &mg), PW_WINDOW_TOO_SHORT, "pw_morph_data_with_band_gains");
    pw_morph_data_free(md);

    /* smoothing in the config, the mode an argument */
    pw_warp_config cfg = pw_warp_config_default();
    CHECK(cfg.smoothing == 0);
    cfg.smoothing = 2;
    pw_warping *sm = NULL;
    CHECK(pw_warping_new(walk, pose, &cfg, PW_MODE_CLEAN, &sm) == PW_OK);
    pw_warping_free(sm);
    cfg.smoothing = 5;
    EXPECT_STATUS(pw_warping_new(walk, pose, &cfg, PW_MODE_CLEAN, &sm), PW_INDEX_OUT_OF_RANGE, "pw_warping_new");
    cfg.smoothing = 0;
    EXPECT_STATUS(pw_warping_new(walk, pose, &cfg, 2, &sm), PW_INVALID_ARGUMENT, "pw_warping_new");
    CHECK(pw_warping_new(walk, pose, &cfg, PW_MODE_CLEAN, &sm) == PW_OK);
    uint32_t mode = 9;
    CHECK(pw_warping_mode(sm, &mode) == PW_OK && mode == PW_MODE_CLEAN);
    pw_warping_free(sm);
    cfg.smoothing = 1;
    CHECK(pw_warping_new(walk, pose, &cfg, PW_MODE_LEGACY, &sm) == PW_OK);
    pw_warp_config back;
    CHECK(pw_warping_config(sm, &back) == PW_OK && back.smoothing == 1);
    CHECK(pw_warping_mode(sm, &mode) == PW_OK && mode == PW_MODE_LEGACY);
    EXPECT_STATUS(pw_warping_mode(NULL, &mode), PW_NULL_POINTER, "pw_warping_mode");
    EXPECT_STATUS(pw_warping_mode(sm, NULL), PW_NULL_POINTER, "pw_warping_mode");
    pw_warping_free(sm);
    cfg.smoothing = 0;

    pw_warping_free(w);
    pw_clip_free(pose);
    pw_clip_free(walk);
}

static void test_timewarp(void) {
    pw_clip *walk = NULL, *run = NULL, *pose = NULL;
    pw_clip_builtin("walk", &walk);
    pw_clip_builtin("run", &run);
    pw_clip_builtin("crouch", &pose);
    pw_morph_data *a = NULL, *b = NULL, *tiny = NULL;
    CHECK(pw_morph_data_new(walk, NULL, PW_MODE_CLEAN, &a) == PW_OK);
    CHECK(pw_morph_data_new(run, NULL, PW_MODE_CLEAN, &b) == PW_OK);
    pw_timewarp *tw = NULL;
    CHECK(pw_timewarp_new(b, a, NULL, PW_MODE_CLEAN, &tw) == PW_OK);
    size_t len = 0;
    CHECK(pw_timewarp_path(tw, 13, PW_CHANNEL_PITCH, NULL, 0, &len) == PW_OK && len >= 61 && len <= 121);
    pw_index_pair path[121];
    CHECK(pw_timewarp_path(tw, 13, PW_CHANNEL_PITCH, path, 121, &needed) == PW_OK);
    CHECK(path[0].target == 0 && path[0].source == 0 && path[len - 1].target == 60 && path[len - 1].source == 60);
    float sig[61];
    CHECK(pw_timewarp_signal(tw, 13, PW_CHANNEL_PITCH, sig, 61, &needed) == PW_OK);
    EXPECT_STATUS(pw_timewarp_path(tw, 13, 0, path, 3, &needed), PW_BUFFER_TOO_SMALL, "pw_timewarp_path");
    EXPECT_STATUS(pw_timewarp_signal(tw, 21, 0, sig, 61, &needed), PW_INDEX_OUT_OF_RANGE, "pw_timewarp_signal");
    EXPECT_STATUS(pw_timewarp_path(tw, 0, 5, NULL, 0, &len), PW_INVALID_ARGUMENT, "pw_timewarp_path");
    pw_timewarp_free(tw);
    pw_timewarp_free(NULL);

    /* the original's CSederberg: the path still runs (0, 0) .. (60, 60); the
       result is on the target's samples and differs from the clean warp */
    pw_timewarp *lg = NULL;
    CHECK(pw_timewarp_new(b, a, NULL, PW_MODE_CLEAN, &tw) == PW_OK);
    CHECK(pw_timewarp_new(b, a, NULL, PW_MODE_LEGACY, &lg) == PW_OK);
    CHECK(pw_timewarp_path(lg, 13, PW_CHANNEL_PITCH, NULL, 0, &len) == PW_OK && len >= 61 && len <= 121);
    CHECK(pw_timewarp_path(lg, 13, PW_CHANNEL_PITCH, path, 121, &needed) == PW_OK);
    CHECK(path[0].target == 0 && path[0].source == 0 && path[len - 1].target == 60 && path[len - 1].source == 60);
    float lsig[61], csig[61];
    CHECK(pw_timewarp_signal(lg, 13, PW_CHANNEL_PITCH, lsig, 61, &needed) == PW_OK);
    CHECK(pw_timewarp_signal(tw, 13, PW_CHANNEL_PITCH, csig, 61, &needed) == PW_OK);
    float most = 0.0f;
    for (int i = 0; i < 61; ++i) most = fmaxf(most, fabsf(lsig[i] - csig[i]));
    CHECK(most > 1e-3f);
    pw_timewarp_free(lg);
    pw_timewarp_free(tw);
    lg = NULL;
    EXPECT_STATUS(pw_timewarp_new(b, a, NULL, 7, &lg), PW_INVALID_ARGUMENT, "pw_timewarp_new");
    /* a source longer than the target: the original reads past the target's array */
    pw_sample_window w2 = {2.0f, 4.0f, 15.0f};
    pw_morph_data *a2 = NULL;
    CHECK(pw_morph_data_new(walk, &w2, PW_MODE_LEGACY, &a2) == PW_OK);
    EXPECT_STATUS(pw_timewarp_new(a2, b, NULL, PW_MODE_LEGACY, &lg), PW_LEGACY_OUT_OF_BOUNDS,
                  "pw_timewarp_new");
    CHECK(pw_timewarp_new(a2, b, NULL, PW_MODE_CLEAN, &lg) == PW_OK);
    pw_timewarp_free(lg);
    lg = NULL;
    pw_morph_data_free(a2);
    EXPECT_STATUS(pw_timewarp_new(NULL, a, NULL, PW_MODE_LEGACY, &lg), PW_NULL_POINTER, "pw_timewarp_new");
    EXPECT_STATUS(pw_timewarp_new(b, a, NULL, PW_MODE_LEGACY, NULL), PW_NULL_POINTER, "pw_timewarp_new");
    CHECK(lg == NULL);

    /* bad input: bone counts, short windows, weights */
    pw_quat three[3] = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
    pw_clip *small = NULL;
    pw_clip_new_pose(three, 3, &small);
    pw_morph_data *c = NULL;
    CHECK(pw_morph_data_new(small, NULL, PW_MODE_CLEAN, &c) == PW_OK);
    tw = NULL;
    EXPECT_STATUS(pw_timewarp_new(b, c, NULL, PW_MODE_CLEAN, &tw), PW_BONE_COUNT_MISMATCH, "pw_timewarp_new");
    pw_sample_window two = {0.0f, 0.1f, 15.0f};
    CHECK(pw_morph_data_new(walk, &two, PW_MODE_CLEAN, &tiny) == PW_OK);
    EXPECT_STATUS(pw_timewarp_new(tiny, tiny, NULL, PW_MODE_CLEAN, &tw), PW_WINDOW_TOO_SHORT, "pw_timewarp_new");
    pw_timewarp_params p = pw_timewarp_params_default();
    CHECK(p.bend_weight == 5.0f && p.stretch_weight == 1.0f && p.kb == 0.5f && p.eb == 1.0f);
    p.stretch_weight = -1.0f;
    EXPECT_STATUS(pw_timewarp_new(b, a, &p, PW_MODE_CLEAN, &tw), PW_INVALID_WEIGHT, "pw_timewarp_new");
    p = pw_timewarp_params_default();
    p.kb = NAN;
    EXPECT_STATUS(pw_timewarp_new(b, a, &p, PW_MODE_CLEAN, &tw), PW_NON_FINITE, "pw_timewarp_new");
    pw_sample_window huge = {0.0f, 300.0f, 15.0f};
    pw_morph_data *h = NULL;
    CHECK(pw_morph_data_new(walk, &huge, PW_MODE_CLEAN, &h) == PW_OK);
    EXPECT_STATUS(pw_timewarp_new(h, h, NULL, PW_MODE_CLEAN, &tw), PW_TOO_LARGE, "pw_timewarp_new");
    CHECK(tw == NULL);

    /* the jog, and weights outside [0, 1] */
    pw_sample_window wa = {2.0f, 6.4f, 15.0f}, wb = {2.0f, 4.8f, 15.0f};
    pw_clip *jog = NULL;
    CHECK(pw_clip_blend_timewarped(walk, &wa, run, &wb, 0.5f, NULL, &jog) == PW_OK);
    float dur = 0;
    CHECK(pw_clip_duration(jog, &dur) == PW_OK && dur > 2.8f && dur < 4.4f);
    pw_clip_free(jog);
    jog = NULL;
    EXPECT_STATUS(pw_clip_blend_timewarped(walk, &wa, run, &wb, 1.5f, NULL, &jog), PW_INVALID_WEIGHT, "pw_clip_blend_timewarped");
    EXPECT_STATUS(pw_clip_blend_timewarped(walk, &wa, run, &wb, -0.1f, NULL, &jog), PW_INVALID_WEIGHT, "pw_clip_blend_timewarped");
    EXPECT_STATUS(pw_clip_blend_timewarped(walk, &wa, run, &wb, NAN, NULL, &jog), PW_NON_FINITE, "pw_clip_blend_timewarped");
    EXPECT_STATUS(pw_clip_blend_timewarped(walk, &wa, small, &wb, 0.5f, NULL, &jog), PW_BONE_COUNT_MISMATCH, "pw_clip_blend_timewarped");
    EXPECT_STATUS(pw_clip_blend_timewarped(walk, NULL, run, &wb, 0.5f, NULL, &jog), PW_NULL_POINTER, "pw_clip_blend_timewarped");
    CHECK(jog == NULL);

    /* the 7.3 method on a warping handle */
    pw_warp_config cfg = pw_warp_config_default();
    CHECK(cfg.method == PW_METHOD_SHIFT);
    cfg.method = PW_METHOD_TIMEWARP_SHIFT;
    pw_warping *w = NULL;
    CHECK(pw_warping_new(walk, pose, &cfg, PW_MODE_CLEAN, &w) == PW_OK);
    pw_quat q;
    CHECK(pw_warping_rotation(w, PW_SOURCE_WARPED, 14, 4.0f, &q) == PW_OK);
    pw_warping_free(w);
    cfg.method = 2;
    EXPECT_STATUS(pw_warping_new(walk, pose, &cfg, PW_MODE_CLEAN, &w), PW_INVALID_ARGUMENT, "pw_warping_new");

    pw_morph_data_free(h);
    pw_morph_data_free(tiny);
    pw_morph_data_free(c);
    pw_clip_free(small);
    pw_morph_data_free(b);
    pw_morph_data_free(a);
    pw_clip_free(pose);
    pw_clip_free(run);
    pw_clip_free(walk);
}

static void test_skeleton(void) {
    pw_skeleton *s = NULL;
    CHECK(pw_skeleton_builtin(&s) == PW_OK);
    size_t n = 0, i = 0;
    CHECK(pw_skeleton_bone_count(s, &n) == PW_OK && n == 21);
    char name[16];
    CHECK(pw_skeleton_bone_name(s, 0, NULL, 0, &needed) == PW_OK && needed == 7); /* "pelvis" and its NUL */
    CHECK(pw_skeleton_bone_name(s, 0, name, sizeof name, &needed) == PW_OK && strcmp(name, "pelvis") == 0);
    EXPECT_STATUS(pw_skeleton_bone_name(s, 0, name, 6, &needed), PW_BUFFER_TOO_SMALL, "pw_skeleton_bone_name");
    CHECK(pw_skeleton_find_bone(s, "calf_l", &i) == PW_OK && i == 14);
    int32_t parent = 0;
    CHECK(pw_skeleton_parent(s, 0, &parent) == PW_OK && parent == -1);
    CHECK(pw_skeleton_parent(s, 14, &parent) == PW_OK && parent == 13);
    pw_vec3 off;
    CHECK(pw_skeleton_rest_offset(s, 14, &off) == PW_OK && fabsf(off.y + 0.43f) < 1e-6f);
    EXPECT_STATUS(pw_skeleton_bone_name(s, 21, name, sizeof name, &needed), PW_INDEX_OUT_OF_RANGE, "pw_skeleton_bone_name");
    EXPECT_STATUS(pw_skeleton_find_bone(s, "tail", &i), PW_UNKNOWN_NAME, "pw_skeleton_find_bone");

    /* joints of the rest pose: the head is above the pelvis, the toes on the floor */
    pw_quat rot[21];
    for (int k = 0; k < 21; k++) rot[k] = qid();
    pw_transform joints[21];
    CHECK(pw_skeleton_model_transforms(s, rot, 21, NULL, joints, 21) == PW_OK);
    CHECK(fabsf(joints[4].position.y - (0.95f + 0.10f + 0.20f + 0.22f + 0.10f)) < 1e-5f);
    CHECK(fabsf(joints[16].position.y) < 1e-5f && fabsf(joints[16].rotation.w - 1.0f) < 1e-6f);
    pw_vec3 root = {1.0f, 2.0f, 3.0f};
    CHECK(pw_skeleton_model_transforms(s, rot, 21, &root, joints, 21) == PW_OK && joints[0].position.x == 1.0f);
    EXPECT_STATUS(pw_skeleton_model_transforms(s, rot, 20, NULL, joints, 21), PW_BONE_COUNT_MISMATCH, "pw_skeleton_model_transforms");
    EXPECT_STATUS(pw_skeleton_model_transforms(s, rot, 21, NULL, joints, 3), PW_BUFFER_TOO_SMALL, "pw_skeleton_model_transforms");
    pw_skeleton_free(s);

    const char *names[3] = {"root", "a", "b"};
    int32_t parents[3] = {-1, 0, 1};
    int32_t cyclic[3] = {-1, 2, 1};
    pw_vec3 offs[3] = {{0, 0, 0}, {0, 1, 0}, {0, 1, 0}};
    CHECK(pw_skeleton_new(names, parents, offs, 3, &s) == PW_OK);
    pw_skeleton_free(s);
    s = NULL;
    EXPECT_STATUS(pw_skeleton_new(names, cyclic, offs, 3, &s), PW_INVALID_HIERARCHY, "pw_skeleton_new");
    const char *dup[3] = {"root", "a", "a"};
    EXPECT_STATUS(pw_skeleton_new(dup, parents, offs, 3, &s), PW_INVALID_HIERARCHY, "pw_skeleton_new");
    EXPECT_STATUS(pw_skeleton_new(names, parents, offs, 0, &s), PW_NO_BONES, "pw_skeleton_new");
    CHECK(s == NULL);
}

/* A ground lookup: a step of *(float *)user under every foot, the points seen counted. */
static size_t lookup_calls;
static void step_under(void *user, const pw_vec3 *at, size_t count, pw_ground *out) {
    ++lookup_calls;
    for (size_t l = 0; l < count; ++l) {
        CHECK(at[l].x == at[l].x && out[l].height == 0.0f && out[l].normal.y == 1.0f);
        out[l].height = *(const float *)user;
    }
}

/* The feet of the built-in walk read from C: contacts per leg (sync
 * markers) and the in-place walk's root speed. */
static void test_feet(void) {
    pw_skeleton *skel = NULL;
    pw_clip *walk = NULL;
    pw_feet *feet = NULL;
    CHECK(pw_skeleton_builtin(&skel) == PW_OK);
    CHECK(pw_clip_builtin("walk", &walk) == PW_OK);
    CHECK(pw_feet_new(skel, walk, NULL, 0, NULL, &feet) == PW_OK);
    size_t legs = 0, n = 0;
    CHECK(pw_feet_legs(feet, NULL, 0, &legs) == PW_OK && legs == 2);
    for (size_t l = 0; l < legs; ++l) {
        pw_contact c[8];
        CHECK(pw_feet_contacts(feet, l, c, 8, &n) == PW_OK && n >= 1 && n <= 8);
        float total = 0;
        for (size_t k = 0; k < n; ++k) {
            float len = c[k].end >= c[k].start ? c[k].end - c[k].start : c[k].end + 1.1f - c[k].start;
            total += len;
            /* the default ramps: 0.2 s, at most a third of the contact */
            float ramp = len / 3.0f < 0.2f ? len / 3.0f : 0.2f;
            CHECK(c[k].ramp_in > ramp - 1e-4f && c[k].ramp_in < ramp + 1e-4f);
            CHECK(c[k].ramp_out > ramp - 1e-4f && c[k].ramp_out < ramp + 1e-4f);
        }
        CHECK(total > 0.3f && total < 0.8f); /* planted 30 to 70 % of the 1.1 s cycle */
    }
    pw_vec3 v;
    CHECK(pw_feet_root_velocity(feet, &v) == PW_OK && v.z > 0.5f && v.z < 2.5f);
    /* on the engine's ground: probe, look it up, apply; the walk itself at
     * weight 0 on a step 10 cm up under both feet is lifted by the step */
    pw_feet_context *ctx = NULL;
    CHECK(pw_feet_context_new(feet, &ctx) == PW_OK);
    pw_quat rot[21];
    pw_vec3 root, at[2];
    CHECK(pw_clip_rotations(walk, 0.2f, rot, 21) == PW_OK);
    CHECK(pw_clip_position(walk, 0, 0.2f, &root) == PW_OK);
    float w = 0.0f, y0 = root.y;
    CHECK(pw_feet_probe(feet, ctx, 0.2f, &w, 1, rot, 21, &root, at, 2) == PW_OK);
    CHECK(at[0].x == at[0].x && at[1].z == at[1].z);
    pw_ground g[2] = {{0.1f, {0, 1, 0}}, {0.1f, {0, 1, 0}}};
    pw_leg_state st[2];
    CHECK(pw_feet_apply_ground(feet, ctx, 0.2f, &w, 1, g, 2, rot, 21, &root, st, 2) == PW_OK);
    CHECK(st[0].active || st[1].active);
    CHECK(root.y > y0 + 0.05f);
    g[1].normal.y = 0.0f;
    CHECK(pw_feet_apply_ground(feet, ctx, 0.2f, &w, 1, g, 2, rot, 21, &root, st, 2) == PW_INVALID_WEIGHT);
    /* the same step looked up inside the pass */
    pw_quat rot2[21];
    pw_vec3 root2;
    CHECK(pw_clip_rotations(walk, 0.2f, rot2, 21) == PW_OK);
    CHECK(pw_clip_position(walk, 0, 0.2f, &root2) == PW_OK);
    float rise = 0.1f;
    CHECK(pw_feet_apply_ground_lookup(feet, ctx, 0.2f, &w, 1, step_under, &rise, rot2, 21, &root2, st, 2) == PW_OK);
    CHECK(lookup_calls == 1 && root2.y == root.y);
    CHECK(pw_feet_apply_ground_lookup(feet, ctx, 0.2f, &w, 1, NULL, &rise, rot2, 21, &root2, st, 2) ==
          PW_NULL_POINTER);
    /* the held pass: a zeroed pw_foot_locks, the planted leg's lock kept by
     * the caller (set mid-contact where the foot is); the same frame again
     * with those locks gives the same answer */
    {
        pw_foot_locks locks = {0}, before;
        pw_quat a[21], b[21];
        pw_vec3 ra, rb;
        float one = 1.0f;
        CHECK(pw_clip_rotations(walk, 0.2f, a, 21) == PW_OK && pw_clip_rotations(walk, 0.2f, b, 21) == PW_OK);
        CHECK(pw_clip_position(walk, 0, 0.2f, &ra) == PW_OK && pw_clip_position(walk, 0, 0.2f, &rb) == PW_OK);
        CHECK(pw_feet_apply_held(feet, ctx, &locks, 0.2f, &one, 1, a, 21, &ra, st, 2) == PW_OK);
        CHECK(locks.held != 0);
        before = locks;
        CHECK(pw_feet_apply_held(feet, ctx, &locks, 0.2f, &one, 1, b, 21, &rb, st, 2) == PW_OK);
        CHECK(memcmp(&before, &locks, sizeof locks) == 0 && ra.y == rb.y && a[14].x == b[14].x && a[14].w == b[14].w);
        CHECK(pw_feet_apply_held(feet, ctx, NULL, 0.2f, &one, 1, a, 21, &ra, st, 2) == PW_NULL_POINTER);
        /* nothing written on failure, the locks included */
        before = locks;
        float nan = NAN;
        CHECK(pw_feet_apply_held(feet, ctx, &locks, 0.25f, &nan, 1, a, 21, &ra, st, 2) == PW_NON_FINITE);
        CHECK(memcmp(&before, &locks, sizeof locks) == 0);
        locks.offset[0].x = INFINITY;
        locks.held |= 1;
        CHECK(pw_feet_apply_held(feet, ctx, &locks, 0.25f, &one, 1, a, 21, &ra, st, 2) == PW_NON_FINITE);
    }
    /* a crowd in one call: two characters, each its own held call's, bit for bit */
    {
        pw_foot_locks crowd_locks[2] = {{0}, {0}}, one_locks[2] = {{0}, {0}};
        float times[2] = {0.2f, 0.55f}, weights[2] = {1.0f, 0.5f}, drops[2];
        pw_quat crowd[2 * 21], one[21];
        pw_vec3 roots[2], r;
        pw_leg_state crowd_states[4];
        for (int c = 0; c < 2; ++c) {
            CHECK(pw_clip_rotations(walk, times[c], crowd + 21 * c, 21) == PW_OK);
            CHECK(pw_clip_position(walk, 0, times[c], &roots[c]) == PW_OK);
        }
        pw_quat input[2 * 21];
        memcpy(input, crowd, sizeof crowd);
        CHECK(pw_feet_apply_batch(feet, ctx, 2, times, weights, 2, crowd_locks, crowd, 42, 21, roots, crowd_states, 4,
                                  drops, NULL, 0) == PW_OK);
        for (int c = 0; c < 2; ++c) {
            memcpy(one, input + 21 * c, sizeof one);
            CHECK(pw_clip_position(walk, 0, times[c], &r) == PW_OK);
            CHECK(pw_feet_apply_held(feet, ctx, &one_locks[c], times[c], &weights[c], 1, one, 21, &r, st, 2) == PW_OK);
            float drop = 0.0f;
            CHECK(pw_feet_context_pelvis_drop(ctx, &drop) == PW_OK && drop == drops[c]);
            CHECK(memcmp(one, crowd + 21 * c, sizeof one) == 0 && memcmp(&r, &roots[c], sizeof r) == 0);
            CHECK(same_locks(&one_locks[c], &crowd_locks[c]));
            CHECK(st[0].active == crowd_states[2 * c].active && st[1].active == crowd_states[2 * c + 1].active);
        }
        /* nothing written on failure: a NaN time of the second character */
        memcpy(input, crowd, sizeof crowd);
        times[1] = NAN;
        CHECK(pw_feet_apply_batch(feet, ctx, 2, times, weights, 2, NULL, crowd, 42, 21, roots, NULL, 0, NULL, NULL, 0) ==
              PW_NON_FINITE);
        CHECK(memcmp(input, crowd, sizeof crowd) == 0);
        /* on the engine's ground: a step 5 cm up under the second character's
         * feet is its own pw_feet_apply_ground's */
        times[1] = 0.55f;
        pw_ground grounds[4] = {{0.0f, {0, 1, 0}}, {0.0f, {0, 1, 0}}, {0.05f, {0, 1, 0}}, {0.05f, {0, 1, 0}}};
        for (int c = 0; c < 2; ++c) {
            CHECK(pw_clip_rotations(walk, times[c], crowd + 21 * c, 21) == PW_OK);
            CHECK(pw_clip_position(walk, 0, times[c], &roots[c]) == PW_OK);
        }
        memcpy(input, crowd, sizeof crowd);
        CHECK(pw_feet_apply_batch(feet, ctx, 2, times, weights, 2, NULL, crowd, 42, 21, roots, NULL, 0, NULL, grounds, 4) ==
              PW_OK);
        memcpy(one, input + 21, sizeof one);
        CHECK(pw_clip_position(walk, 0, times[1], &r) == PW_OK);
        CHECK(pw_feet_apply_ground(feet, ctx, times[1], &weights[1], 1, grounds + 2, 2, one, 21, &r, st, 2) == PW_OK);
        CHECK(memcmp(one, crowd + 21, sizeof one) == 0 && memcmp(&r, &roots[1], sizeof r) == 0);
        CHECK(pw_feet_apply_batch(feet, ctx, 2, times, weights, 2, NULL, crowd, 42, 21, roots, NULL, 0, NULL, grounds, 3) ==
              PW_COUNT_MISMATCH);
        /* held on the ground, one call: the batch of one with locks */
        pw_foot_locks held_one = {0}, held_batch[1] = {{0}};
        pw_quat by_batch[21];
        memcpy(one, input + 21, sizeof one);
        memcpy(by_batch, input + 21, sizeof by_batch);
        pw_vec3 r_one, r_batch;
        CHECK(pw_clip_position(walk, 0, times[1], &r_one) == PW_OK && pw_clip_position(walk, 0, times[1], &r_batch) == PW_OK);
        CHECK(pw_feet_apply_held_ground(feet, ctx, &held_one, times[1], &weights[1], 1, grounds + 2, 2, one, 21, &r_one, st,
                                        2) == PW_OK);
        CHECK(pw_feet_apply_batch(feet, ctx, 1, times + 1, weights + 1, 1, held_batch, by_batch, 21, 21, &r_batch, NULL, 0,
                                  NULL, grounds + 2, 2) == PW_OK);
        CHECK(memcmp(one, by_batch, sizeof one) == 0 && same_locks(&held_one, &held_batch[0]));
        CHECK(pw_feet_apply_held_ground(feet, ctx, NULL, times[1], &weights[1], 1, grounds + 2, 2, one, 21, &r_one, st,
                                        2) == PW_NULL_POINTER);
    }
    pw_feet_context_free(ctx);
    pw_feet_free(feet);
    pw_clip_free(walk);
    pw_skeleton_free(skel);
}

/* q v q^-1 for a unit q */
static pw_vec3 rotate(pw_quat q, pw_vec3 v) {
    float tx = 2 * (q.y * v.z - q.z * v.y), ty = 2 * (q.z * v.x - q.x * v.z), tz = 2 * (q.x * v.y - q.y * v.x);
    pw_vec3 r = {v.x + q.w * tx + (q.y * tz - q.z * ty), v.y + q.w * ty + (q.z * tx - q.x * tz),
                 v.z + q.w * tz + (q.x * ty - q.y * tx)};
    return r;
}

static void test_two_bone_ik(void) {
    /* a leg reaching a point within its reach: the corrections put the ankle there */
    pw_two_bone_ik job = {{0, 1, 0}, {0, 0.56f, 0.08f}, {0, 0.14f, 0.02f}, {0.1f, 0.3f, 0.1f}, {0, 0, 1}, 1.0f, 1.0f};
    pw_two_bone_ik_result r;
    CHECK(pw_two_bone_ik_run(&job, &r) == PW_OK && r.reached);
    pw_vec3 thigh = {job.mid.x - job.start.x, job.mid.y - job.start.y, job.mid.z - job.start.z};
    pw_vec3 calf = {job.end.x - job.mid.x, job.end.y - job.mid.y, job.end.z - job.mid.z};
    pw_vec3 t1 = rotate(r.start_correction, thigh), c1 = rotate(r.mid_correction, rotate(r.start_correction, calf));
    float ex = job.start.x + t1.x + c1.x - job.target.x, ey = job.start.y + t1.y + c1.y - job.target.y,
          ez = job.start.z + t1.z + c1.z - job.target.z;
    CHECK(sqrtf(ex * ex + ey * ey + ez * ez) < 1e-4f);
    /* out of reach: not reached; a soften of 0: refused, the output untouched */
    job.target.y = -2.0f;
    CHECK(pw_two_bone_ik_run(&job, &r) == PW_OK && !r.reached);
    job.soften = 0.0f;
    r.reached = true;
    CHECK(pw_two_bone_ik_run(&job, &r) == PW_INVALID_WEIGHT && r.reached);
}

/* Gait: the built-in walk and run blended in step by speed; one cycle at
 * full weight is that cycle at its own time, the phase moves on, bad input
 * is refused with nothing written. */
static void test_gait(void) {
    pw_skeleton* skel = NULL;
    pw_clip *walk = NULL, *run = NULL;
    CHECK(pw_skeleton_builtin(&skel) == PW_OK);
    CHECK(pw_clip_builtin("walk", &walk) == PW_OK && pw_clip_builtin("run", &run) == PW_OK);
    const pw_clip* cycles[2] = {run, walk};
    pw_gait* gait = NULL;
    CHECK(pw_gait_new(skel, cycles, 2, &gait) == PW_OK);
    size_t count = 0;
    float speeds[2] = {0.0f, 0.0f};
    CHECK(pw_gait_info(gait, &count, speeds, 2) == PW_OK && count == 2);
    CHECK(speeds[0] > 0.0f && speeds[1] > speeds[0]); /* slowest (the walk) first */
    pw_gait_context* ctx = NULL;
    CHECK(pw_gait_context_new(gait, &ctx) == PW_OK);
    float w[2], duration = 0.0f, walk_duration = 0.0f, run_duration = 0.0f;
    CHECK(pw_clip_duration(walk, &walk_duration) == PW_OK && pw_clip_duration(run, &run_duration) == PW_OK);
    CHECK(pw_gait_weights_for_speed(gait, 0.5f * (speeds[0] + speeds[1]), w, 2, &duration) == PW_OK);
    CHECK(w[0] > 0.0f && w[1] > 0.0f && fabsf(w[0] + w[1] - 1.0f) < 1e-6f);
    CHECK(duration > run_duration && duration < walk_duration);
    pw_quat out[21];
    float phase = 0.0f;
    for (int f = 0; f < 120; f++) {
        CHECK(pw_gait_evaluate(gait, ctx, phase, w, 2, out, 21) == PW_OK);
        for (int b = 0; b < 21; b++) {
            float n = out[b].x * out[b].x + out[b].y * out[b].y + out[b].z * out[b].z + out[b].w * out[b].w;
            if (fabsf(n - 1.0f) > 1e-5f) {
                CHECK(!"a unit rotation");
                break;
            }
        }
        float next = 0.0f;
        CHECK(pw_gait_advance(gait, phase, 1.0f / 60.0f, w, 2, &next) == PW_OK);
        float step = next - phase;
        if (step < 0.0f) step += 1.0f;
        CHECK(fabsf(step - 1.0f / 60.0f / duration) < 1e-5f);
        phase = next;
    }
    /* the walk alone at phase 0 is a walk pose */
    float only_walk[2] = {1.0f, 0.0f};
    CHECK(pw_gait_evaluate(gait, ctx, 0.0f, only_walk, 2, out, 21) == PW_OK);
    /* bad input: nothing written */
    pw_quat keep[21];
    for (int b = 0; b < 21; b++) keep[b] = qid();
    float bad[2] = {-1.0f, 2.0f};
    EXPECT_STATUS(pw_gait_evaluate(gait, ctx, 0.1f, bad, 2, keep, 21), PW_INVALID_WEIGHT, "pw_gait_evaluate");
    EXPECT_STATUS(pw_gait_evaluate(gait, ctx, 0.1f, w, 2, keep, 20), PW_BUFFER_TOO_SMALL, "pw_gait_evaluate");
    CHECK(keep[0].w == 1.0f && keep[20].w == 1.0f);
    EXPECT_STATUS(pw_gait_new(skel, cycles, 1, &gait), PW_TOO_LARGE, "pw_gait_new");
    /* the feet pass after the blend: a planted ankle keeps still in the
       world (the character moving at the speed) over three seconds */
    {
        size_t ankles[2];
        CHECK(pw_skeleton_find_bone(skel, "foot_l", &ankles[0]) == PW_OK);
        CHECK(pw_skeleton_find_bone(skel, "foot_r", &ankles[1]) == PW_OK);
        float speed = 0.5f * (speeds[0] + speeds[1]), blended[2] = {0.0f, 0.0f}, next = 0.0f;
        pw_gait_locks locks;
        memset(&locks, 0, sizeof locks);
        pw_vec3 root = {0.0f, 0.0f, 0.0f}, anchor[2];
        int planted[2] = {0, 0}, frames_planted = 0;
        float skate = 0.0f, travelled = 0.0f;
        pw_transform model[21];
        pw_gait_job job;
        memset(&job, 0, sizeof job);
        job.gait = gait;
        job.context = ctx;
        job.dt = 1.0f / 60.0f;
        job.speed = speed;
        job.ahead.z = 1.0f;
        job.out = out;
        job.out_count = 21;
        job.root = &root;
        job.next_phase = &next;
        job.weights = blended;
        job.weight_count = 2;
        job.locks = &locks;
        for (int f = 0; f < 180; f++) {
            CHECK(pw_gait_job_run(&job) == PW_OK);
            CHECK(pw_skeleton_model_transforms(skel, out, 21, &root, model, 21) == PW_OK);
            for (int l = 0; l < 2; l++) {
                float c = 0.0f;
                CHECK(pw_gait_contact(gait, (size_t)l, job.phase, blended, 2, &c) == PW_OK);
                pw_vec3 a = model[ankles[l]].position;
                a.z += travelled;
                if (c >= 1.0f) {
                    if (!planted[l]) anchor[l] = a;
                    planted[l] = 1;
                    frames_planted++;
                    float dx = a.x - anchor[l].x, dz = a.z - anchor[l].z;
                    float d = sqrtf(dx * dx + dz * dz);
                    if (d > skate) skate = d;
                } else {
                    planted[l] = 0;
                }
            }
            travelled += speed * job.dt;
            job.phase = next;
        }
        CHECK(frames_planted > 60);
        CHECK(skate < 0.005f);
        CHECK(locks.held != 0 || frames_planted > 0);
        /* a held lock that is not finite: refused, nothing written */
        pw_gait_locks bad = locks;
        bad.held = 1;
        bad.lock[0].x = NAN;
        pw_vec3 r = {0.0f, 0.9f, 0.0f};
        for (int b = 0; b < 21; b++) keep[b] = qid();
        EXPECT_STATUS(pw_gait_plant(gait, ctx, 0.2f, w, 2, (pw_vec3){0.0f, 0.0f, -0.02f}, &bad, keep, 21, &r),
                      PW_NON_FINITE, "pw_gait_plant");
        CHECK(r.y == 0.9f && keep[13].w == 1.0f && bad.held == 1);
        EXPECT_STATUS(pw_gait_contact(gait, 2, 0.2f, w, 2, &skate), PW_INDEX_OUT_OF_RANGE, "pw_gait_contact");
    }
    /* past the run's speed the job is the pieces by hand: the blend, each
       leg's stride by its stance, the phase at the cadence */
    {
        float speed = 1.7f * speeds[1], blended[2] = {0.0f, 0.0f}, natural = 0.0f, next = 0.0f, by_hand = 0.0f;
        float cadence = 0.0f, stride = 0.0f, d = 0.0f;
        pw_quat job_out[21], hand[21];
        pw_vec3 ahead = {0.0f, 0.0f, 1.0f}, root = {0.0f, 0.0f, 0.0f};
        pw_gait_job job;
        memset(&job, 0, sizeof job);
        job.gait = gait;
        job.context = ctx;
        job.phase = 0.37f;
        job.dt = 1.0f / 60.0f;
        job.speed = speed;
        job.ahead = ahead;
        job.out = job_out;
        job.out_count = 21;
        job.root = &root;
        job.next_phase = &next;
        CHECK(pw_gait_job_run(&job) == PW_OK);
        CHECK(pw_gait_weights_for_speed(gait, speed, blended, 2, &d) == PW_OK);
        CHECK(pw_gait_speed(gait, blended, 2, &natural) == PW_OK);
        CHECK(pw_gait_cadence_and_stride(speed / natural, &cadence, &stride) == PW_OK);
        CHECK(fabsf(cadence - sqrtf(1.7f)) < 1e-3f && cadence == stride);
        float scales[2];
        for (int l = 0; l < 2; l++) {
            float st = -1.0f;
            CHECK(pw_gait_stance(gait, (size_t)l, job.phase, blended, 2, &st) == PW_OK);
            CHECK(st >= 0.0f && st <= 1.0f);
            scales[l] = 1.0f + (stride - 1.0f) * st;
        }
        CHECK(pw_gait_evaluate(gait, ctx, job.phase, blended, 2, hand, 21) == PW_OK);
        CHECK(pw_gait_stride_warp_legs(gait, ctx, ahead, scales, 2, hand, 21, &root) == PW_OK);
        CHECK(memcmp(hand, job_out, sizeof hand) == 0);
        CHECK(pw_gait_advance(gait, job.phase, job.dt * cadence, blended, 2, &by_hand) == PW_OK);
        CHECK(by_hand == next);
        EXPECT_STATUS(pw_gait_stride_warp_legs(gait, ctx, ahead, scales, 1, hand, 21, &root), PW_COUNT_MISMATCH,
                      "pw_gait_stride_warp_legs");
        EXPECT_STATUS(pw_gait_cadence_and_stride(2.0f, NULL, &stride), PW_NULL_POINTER, "pw_gait_cadence_and_stride");
    }
    pw_gait_context_free(ctx);
    pw_gait_free(gait);
    pw_gait_free(NULL);
    pw_gait_context_free(NULL);
    pw_clip_free(walk);
    pw_clip_free(run);
    pw_skeleton_free(skel);
}

/* A crowd in one call: each character bit for bit the single call. */
static void test_layer_batch(void) {
    pw_clip *walk = NULL, *crouch = NULL, *sad = NULL;
    CHECK(pw_clip_builtin("walk", &walk) == PW_OK);
    CHECK(pw_clip_builtin("crouch", &crouch) == PW_OK && pw_clip_builtin("sad", &sad) == PW_OK);
    pw_live_walk* live = NULL;
    CHECK(pw_live_walk_new(walk, &live) == PW_OK);
    const pw_clip* poses[2] = {crouch, sad};
    pw_layer* layer = NULL;
    CHECK(pw_layer_new(live, poses, 2, NULL, &layer) == PW_OK);
    CHECK(pw_layer_prepare_batch(layer) == PW_OK);
    EXPECT_STATUS(pw_layer_prepare_batch(NULL), PW_NULL_POINTER, "pw_layer_prepare_batch");
    enum { N = 19, B = 21, STRIDE = 23 };
    float times[N], weights[2 * N], mask[N * 2 * B];
    for (int c = 0; c < N; c++) {
        times[c] = 0.37f * (float)c - 2.0f;
        weights[2 * c] = 0.05f * (float)c;
        weights[2 * c + 1] = 1.0f - 0.04f * (float)c;
        for (int k = 0; k < 2 * B; k++) mask[(c * 2 * B) + k] = (float)((c + k) % 3) * 0.5f;
    }
    static pw_quat out[(N - 1) * STRIDE + B];
    for (int pass = 0; pass < 2; pass++) {
        const float* m = pass ? mask : NULL;
        CHECK(pw_layer_evaluate_batch(layer, times, N, weights, 2 * N, m, pass ? N * 2 * B : 0, out,
                                      (N - 1) * STRIDE + B, STRIDE) == PW_OK);
        int same = 1;
        for (int c = 0; c < N; c++) {
            pw_quat one[B];
            CHECK(pw_layer_evaluate(layer, times[c], weights + 2 * c, 2, m ? m + c * 2 * B : NULL, m ? 2 * B : 0, one,
                                    B) == PW_OK);
            same &= memcmp(one, out + c * STRIDE, sizeof one) == 0;
        }
        CHECK(same);
    }
    EXPECT_STATUS(pw_layer_evaluate_batch(layer, times, N, weights, 2 * N, NULL, 0, out, (N - 1) * STRIDE + B, 20),
                  PW_BUFFER_TOO_SMALL, "pw_layer_evaluate_batch");
    pw_layer_free(layer);
    pw_live_walk_free(live);
    pw_clip_free(walk);
    pw_clip_free(crouch);
    pw_clip_free(sad);
}

int main(void) {
    test_versions_and_defaults();
    test_layer_batch();
    test_two_bone_ik();
    test_happy_path();
    test_clip_from_arrays();
    test_bad_input();
    test_skeleton();
    test_filter();
    test_timewarp();
    test_feet();
    test_gait();
    return check_summary("c_api");
}
