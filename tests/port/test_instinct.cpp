// The port kit (include/posewarp/instinct.hpp): the ieResult mapping for
// every pw_status, each bad-input path, the members code reads directly, an
// engine's own IAnimation against the ready ClipAnimation, and CSederberg.
// Built with and without exceptions, with -Wall -Wextra -Wpedantic -Werror.
#include <posewarp/instinct.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace IE;

static int passed, failed;

#define CHECK(cond)                                                                                 \
    do {                                                                                            \
        if (cond) {                                                                                 \
            passed++;                                                                               \
        } else {                                                                                    \
            failed++;                                                                               \
            std::printf("%s:%d: CHECK failed: %s (last error: %s)\n", __FILE__, __LINE__, #cond, \
                        ieLastError());                                                             \
        }                                                                                           \
    } while (0)

// An engine's own animation class, keys in plain arrays: what a porting team writes.
class EngineAnimation : public Models::IAnimation {
public:
    struct Track {
        std::vector<float> times;
        std::vector<QUATERNION> rotations;
    };
    std::vector<Track> tracks;
    float length = 0.0f;

    ieUInt16 getNumBones() const override { return static_cast<ieUInt16>(tracks.size()); }
    float getLength() const override { return length; }
    ieUInt32 getNumRotationKeys(ieUInt16 bone) const override {
        return bone < tracks.size() ? static_cast<ieUInt32>(tracks[bone].times.size()) : 0;
    }
    ieResult getRotationKey(ieUInt16 bone, ieUInt32 key, float& time, QUATERNION& rot) const override {
        if (bone >= tracks.size() || key >= tracks[bone].times.size()) return IE_E_BOUNDS;
        time = tracks[bone].times[key];
        rot = tracks[bone].rotations[key];
        return IE_S_OK;
    }
    ieUInt32 getNumPositionKeys(ieUInt16) const override { return 0; }
    ieResult getPositionKey(ieUInt16, ieUInt32, float&, VECTOR&) const override { return IE_E_BOUNDS; }
};

// The same keys as `clip`, in an EngineAnimation.
static EngineAnimation copyKeys(const ClipAnimation& clip) {
    EngineAnimation e;
    e.length = clip.getLength();
    for (ieUInt16 b = 0; b < clip.getNumBones(); ++b) {
        EngineAnimation::Track t;
        for (ieUInt32 k = 0; k < clip.getNumRotationKeys(b); ++k) {
            float time = 0;
            QUATERNION q{};
            clip.getRotationKey(b, k, time, q);
            t.times.push_back(time);
            t.rotations.push_back(q);
        }
        e.tracks.push_back(t);
    }
    return e;
}

static bool same(const QUATERNION& a, const QUATERNION& b, float tol) {
    float d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
    return std::fabs(std::fabs(d) - 1.0f) <= tol;
}

static void mapping() {
    // every status has a code; PW_OK alone succeeds; the documented groups
    int statuses = 0;
    for (uint32_t s = 0; std::strcmp(pw_status_name(s), "PW_UNKNOWN_STATUS") != 0; ++s, ++statuses) {
        ieResult r = ieResultFromStatus(static_cast<pw_status>(s));
        CHECK(s == PW_OK ? r == IE_S_OK : Failed(r));
    }
    CHECK(statuses == 27);
    CHECK(ieResultFromStatus(PW_NULL_POINTER) == IE_E_POINTER);
    CHECK(ieResultFromStatus(PW_NON_FINITE) == IE_E_INVALIDARG);
    CHECK(ieResultFromStatus(PW_INVALID_SCHEDULE) == IE_E_INVALIDARG);
    CHECK(ieResultFromStatus(PW_INDEX_OUT_OF_RANGE) == IE_E_BOUNDS);
    CHECK(ieResultFromStatus(PW_BONE_COUNT_MISMATCH) == IE_E_MISMATCH);
    CHECK(ieResultFromStatus(PW_OUT_OF_MEMORY) == IE_E_OUTOFMEMORY);
    CHECK(ieResultFromStatus(PW_PARSE_ERROR) == IE_E_FILE);
    CHECK(ieResultFromStatus(PW_LEGACY_OUT_OF_BOUNDS) == IE_E_LEGACY_BOUNDS);
    CHECK(ieResultFromStatus(PW_PANIC) == IE_E_FAIL);
    CHECK(ieResultFromStatus(static_cast<pw_status>(1000)) == IE_E_FAIL);
}

static void bad_input() {
    ClipAnimation walk, pose, cmu;
    CHECK(Succeeded(ClipAnimation::builtin("walk", walk)));
    CHECK(Succeeded(ClipAnimation::builtin("stoop", pose)));
    CHECK(ClipAnimation::builtin("no such clip", cmu) == IE_E_INVALIDARG);
    CHECK(std::strstr(ieLastError(), "no such clip") != nullptr);
    CEntityComponentRef<Models::IAnimation> w(&walk), p(&pose), none;

    CWarping warping;
    QUATERNION q{};
    VECTOR v{};
    // reads before init
    CHECK(warping.getRotation(0, &q, 3.0f) == IE_E_NOTINIT);
    CHECK(warping.getBlendedWarpRotation(0, q, 3.0f) == IE_E_NOTINIT);
    CHECK(warping.WarpAnimPose() == IE_E_NOTINIT);
    CHECK(warping.getBlendedWarp(2, 3, 4, 5, w) == IE_E_NOTINIT);
    // NULL animations
    CHECK(warping.init(none, p) == IE_E_POINTER);
    CHECK(warping.init(w, none) == IE_E_POINTER);
    CHECK(warping.setTime(1.0f, none) == IE_E_POINTER);
    CHECK(warping.SampleAnimation(warping.m_Source, none) == IE_E_POINTER);
    // mismatched bones: a 21-bone walk and a 3-bone pose
    EngineAnimation tiny;
    tiny.length = 0;
    for (int b = 0; b < 3; ++b) tiny.tracks.push_back({{0.0f}, {QUATERNION{0, 0, 0, 1}}});
    CEntityComponentRef<Models::IAnimation> t(&tiny);
    CHECK(warping.init(w, t) == IE_E_MISMATCH);
    CHECK(std::strstr(ieLastError(), "bone") != nullptr);
    CHECK(warping.getRotation(0, &q, 3.0f) == IE_E_NOTINIT);  // a failed init leaves nothing half-made
    // an engine animation with unsorted keys
    EngineAnimation unsorted = copyKeys(walk);
    std::swap(unsorted.tracks[2].times[0], unsorted.tracks[2].times[1]);
    CEntityComponentRef<Models::IAnimation> u(&unsorted);
    CHECK(warping.init(u, p) == IE_E_INVALIDARG);
    // (#23, 10) the message names the method and says why
    CHECK(std::strstr(ieLastError(), "CWarping::init") != nullptr && std::strstr(ieLastError(), "not strictly after") != nullptr);
    // a good init, then bad reads
    CHECK(Succeeded(warping.init(w, p)));
    CHECK(warping.getRotation(21, &q, 3.0f) == IE_E_BOUNDS);
    CHECK(warping.getRotation(0, nullptr, 3.0f) == IE_E_POINTER);
    CHECK(warping.getRotation(0, &q, NAN) == IE_E_INVALIDARG);
    CHECK(warping.getPosition(99, &v, 3.0f) == IE_E_BOUNDS);
    CHECK(warping.getLowPassRotation(0, q, 40, 3.0f) == IE_E_BOUNDS);
    CHECK(warping.setTime(INFINITY, w) == IE_E_INVALIDARG);
    // schedule times: the original takes any four (legacy too); NaN is refused
    CHECK(Succeeded(warping.getBlendedWarp(5.0f, 4.0f, 3.0f, 2.5f, w)));
    CHECK(warping.getBlendedWarp(2.0f, 3.5f, INFINITY, 6.0f, w) == IE_E_INVALIDARG);
    CHECK(std::strstr(ieLastError(), "schedule") != nullptr);
    // (#26, 11) messages name the method called, not the C function under it
    CHECK(std::strncmp(ieLastError(), "CWarping::getBlendedWarp: ", 26) == 0);
    CHECK(warping.getRotation(21, &q, 3.0f) == IE_E_BOUNDS);
    CHECK(std::strncmp(ieLastError(), "CWarping::getRotation: ", 23) == 0);
    CHECK(warping.getBlendedWarp(2.0f, NAN, 4.0f, 5.0f, w) == IE_E_INVALIDARG);
    CHECK(warping.getBlendedWarp(2.0f, 3.5f, 4.5f, 6.0f, none) == IE_E_POINTER);
    // a refused schedule keeps the table it had
    CHECK(warping.m_BlendedWarpSize == 17 && warping.m_pQBlendedWarpDisplayArray != nullptr);
    // (#26, 3) on the 1.1 s walk the original's getBlendedWarpRotation reads
    // past its 17-entry table at every time (its search spans 61 entries)
    CHECK(warping.getBlendedWarpRotation(0, q, 3.0f) == IE_E_LEGACY_BOUNDS);
    CHECK(std::strstr(ieLastError(), "getBlendedWarpRotation") != nullptr);
    // the original takes schedule times outside the sampled window (its table
    // reads the sampled walk, clamped, before walk1): legacy mode does too
    CHECK(Succeeded(warping.getBlendedWarp(1.0f, 3.0f, 4.0f, 5.0f, w)));
    {
        CWarping clean(PW_MODE_CLEAN);
        CHECK(Succeeded(clean.init(w, p)));
        CHECK(clean.getBlendedWarp(1.0f, 3.0f, 4.0f, 5.0f, w) == IE_E_INVALIDARG);
        CHECK(clean.getBlendedWarp(5.0f, 4.0f, 3.0f, 2.5f, w) == IE_E_INVALIDARG);
        CHECK(std::strncmp(ieLastError(), "CWarping::getBlendedWarp: ", 26) == 0);
        CHECK(Succeeded(clean.getBlendedWarpRotation(0, q, 3.0f)));
    }
    // the display arrays, on the arrays as they stand: before any sum, nothing to convert
    {
        CWarping fresh;
        CHECK(fresh.fillQDisplayArray(warping.m_Source) == IE_E_NOTINIT);
        CHECK(fresh.eulerSumMorphed() == IE_E_NOTINIT);
    }
    CHECK(Succeeded(warping.eulerSumMorphed()) && warping.m_pEDisplayArray != nullptr);
    CHECK(Succeeded(warping.fillQDisplayArray(warping.m_Source)) && warping.m_pQDisplayArray != nullptr);
    CHECK(warping.lowPassTimeWarpedSignal() == IE_E_NOTIMPL);
    CHECK(warping.getBoneSampleArray(nullptr) == IE_S_OK);
    CHECK(Succeeded(warping.WarpAnimPose()) && Succeeded(warping.calculateResultLowPass(warping.m_Result)));
    CHECK(Succeeded(warping.fillNonFilteredTimeWarpQDisplayArray()) && Succeeded(warping.fillQSignalArray(warping.m_Source)));

    CMorphData empty, sized;
    sized.initB(4.0f, 15, 21);
    CSederberg noSamples(empty, empty, sized, 2.0f, 6.0f);
    CHECK(noSamples.getResult() == IE_E_NOTINIT);
    CSederberg wrongSize(warping.m_Source, warping.m_BlendedAnim, empty, 2.0f, 6.0f);
    CHECK(wrongSize.getResult() == IE_E_MISMATCH);
    CHECK(empty.m_pBandPassArray == nullptr);
}

static void members() {
    ClipAnimation walk, pose;
    CHECK(Succeeded(ClipAnimation::builtin("walk", walk)));
    CHECK(Succeeded(ClipAnimation::builtin("crouch", pose)));
    CEntityComponentRef<Models::IAnimation> w(&walk), p(&pose);
    for (pw_mode mode : {PW_MODE_LEGACY, PW_MODE_CLEAN}) {
        CWarping warping(mode);
        CHECK(Succeeded(warping.init(w, p)));
        // what the original's init leaves in them
        CHECK(warping.m_WarpStartTime == 2.0f && warping.m_WarpEndTime == 6.0f && warping.m_WarpPeriodLength == 4.0f);
        CHECK(warping.m_Source.m_noSamples == 61 && warping.m_Source.m_noBoneTracks == 21);
        CHECK(warping.m_Source.m_noFrequencyBands == 1);  // convertAnimToEulers sets it to 1
        CHECK(warping.m_Result.m_noSamples == 61 && warping.m_NumSamples == 61);
        CHECK(warping.m_BlendedWarpSize == 17);  // 0, 1/15, .. below the walk's 1.1 s
        bool times = true, rotations = true;
        for (int k = 0; k < 61; ++k) {
            const ROT_KEY& key = warping.m_Source.m_pBoneSampleArray[3].pRotKeys[k];
            times = times && std::fabs(key.time - (2.0f + float(k) / 15.0f)) < 1e-5f;
            QUATERNION r{};
            CHECK(Succeeded(warping.getRotation(3, &r, key.time)));
            rotations = rotations && same(r, key.rot, 1e-6f);
            // the tables getMorphedRotation and get1PassRotation read
            CHECK(Succeeded(warping.get1PassRotation(3, &r, key.time)));
            rotations = rotations && same(r, warping.m_pQ1PassDisplayArray[3].pRotKeys[k].rot, 1e-6f);
        }
        CHECK(times && rotations);
        // the warp's mean is the pose (7.4): band pass 0 of m_Result holds the shifted signal
        EULER e{};
        QUATERNION pq{};
        pose.setTime(0.0f);
        CHECK(Succeeded(pose.getRotation(5, &pq)));
        CHECK(Succeeded(warping.convertToEuler(pq, e)));
        float mean = 0;
        for (int k = 0; k < 61; ++k) mean += warping.m_Result.m_pBandPassArray[0].SignalBone[5].pSigEuler[k].x;
        CHECK(std::fabs(mean / 61 - e.x) < 1e-4f);
        // the original's Euler helpers (legacy) and the library's (clean) agree away from the lock
        QUATERNION back{};
        CHECK(Succeeded(warping.convertToQuaternion(e, back)));
        CHECK(same(back, pq, 1e-5f));
        // the low passes as quaternions and calculateLowPass's arrays
        CHECK(warping.m_pQLowPassArray != nullptr);
        QUATERNION lp{};
        CHECK(Succeeded(warping.getLowPassRotation(4, lp, 3, 3.0f)));
        CHECK(same(lp, warping.m_pQLowPassArray[3].SignalBone[4].pSigQuaternion[15], 1e-5f));
        // (#26, 9) init's convertAnimToEulers leaves m_Source one band: the
        // original's calculateLowPass then converts the signal and filters
        // nothing, and its fillQSignalArray makes one level (legacy); the
        // clean mode filters every band
        bool legacy = mode == PW_MODE_LEGACY;
        CHECK(Succeeded(warping.calculateLowPass(warping.m_Source)));
        CHECK(warping.m_Source.m_noFrequencyBands == (legacy ? 1 : 5));
        CHECK(Succeeded(warping.fillQSignalArray(warping.m_Source)));
        CHECK(Succeeded(warping.getLowPassRotation(4, lp, 0, 3.0f)));
        CHECK((warping.getLowPassRotation(4, lp, 3, 3.0f) == IE_E_BOUNDS) == legacy);
    }
}

static void engine_adapter() {
    // an engine's animation gives the same warp as the ready adapter
    ClipAnimation walk, pose;
    CHECK(Succeeded(ClipAnimation::builtin("walk", walk)));
    CHECK(Succeeded(ClipAnimation::builtin("sad", pose)));
    EngineAnimation engineWalk = copyKeys(walk), enginePose = copyKeys(pose);
    CEntityComponentRef<Models::IAnimation> w(&walk), p(&pose), ew(&engineWalk), ep(&enginePose);
    CWarping a, b;
    CHECK(Succeeded(a.init(w, p)));
    CHECK(Succeeded(b.init(ew, ep)));
    bool equal = true;
    for (ieUInt16 bone = 0; bone < 21; ++bone)
        for (float t = 2.0f; t <= 6.0f; t += 0.137f) {
            QUATERNION qa{}, qb{};
            CHECK(Succeeded(a.get1PassRotation(bone, &qa, t)) && Succeeded(b.get1PassRotation(bone, &qb, t)));
            equal = equal && same(qa, qb, 1e-6f);
        }
    CHECK(equal);
    // Instinct's stateful reads on the engine's class go through the kit's clip
    engineWalk.setTime(0.5f);
    walk.setTime(0.5f);
    QUATERNION qa{}, qb{};
    CHECK(Succeeded(engineWalk.getRotation(7, &qa)) && Succeeded(walk.getRotation(7, &qb)) && same(qa, qb, 1e-6f));
}

static void sederberg() {
    // CSederberg on a CWarping's banks (init's commented-out call), legacy and clean
    ClipAnimation walk, pose;
    CHECK(Succeeded(ClipAnimation::builtin("walk", walk)));
    CHECK(Succeeded(ClipAnimation::builtin("stoop", pose)));
    CEntityComponentRef<Models::IAnimation> w(&walk), p(&pose);
    CWarping warping;
    CHECK(Succeeded(warping.init(w, p)));
    CMorphData result;
    result.initB(4.0f, 15, 21);
    for (pw_mode mode : {PW_MODE_LEGACY, PW_MODE_CLEAN}) {
        CSederberg s(warping.m_Source, warping.m_BlendedAnim, result, warping.m_WarpStartTime, warping.m_WarpEndTime,
                     mode);
        CHECK(Succeeded(s.getResult()));
        CHECK(s.m_NoDownPoints == 61 && s.m_NoAcrossPoints == 61);
        // legacy: the original's m_vPathResult, the last grid's path points
        // (at least a's 61); clean: a's samples
        CHECK(mode == PW_MODE_LEGACY ? s.handle() == nullptr && s.m_vPathResult.size() >= 61
                                     : s.handle() != nullptr && s.m_vPathResult.size() == 61);
        // the result's band 0 is the library's warped signal, timed by a
        // (legacy: grid by grid on the arrays, as the library's legacy warp of the banks)
        pw_timewarp* t = nullptr;
        CHECK(pw_timewarp_new(warping.m_Source.handle(), warping.m_BlendedAnim.handle(), nullptr, mode, &t) == PW_OK);
        posewarp::TimeWarp whole(t);
        std::vector<float> v(61);
        size_t n = 0;
        CHECK(pw_timewarp_signal(whole.get(), 20, PW_CHANNEL_BANK, v.data(), v.size(), &n) == PW_OK && n == 61);
        bool equal = true;
        for (int k = 0; k < 61; ++k) {
            equal = equal && result.m_pBandPassArray[0].SignalBone[20].pSigEuler[k].z == v[size_t(k)];
            equal = equal && result.m_pBandPassArray[0].SignalBone[20].time[k] ==
                                 warping.m_Source.m_pBoneSampleArray[20].pRotKeys[k].time;
        }
        CHECK(equal);
    }
    MYPOINT a{1, 2}, b{3, 4};
    CSederberg s(warping.m_Source, warping.m_BlendedAnim, result, 2.0f, 6.0f);
    CHECK(s.crossProduct(a, b) == -2.0f && s.dotProduct(a, b) == 11.0f && s.maximum(1, 2) == 2 && s.minimum(1, 2) == 1);
    std::vector<MYPOINT> pts{a, b};
    CHECK(s.average(pts).x == 2.0f && s.average(pts).y == 3.0f);
}

static void engine_keys_as_they_are() {
    ClipAnimation walk, pose;
    CHECK(Succeeded(ClipAnimation::builtin("walk", walk)));
    CHECK(Succeeded(ClipAnimation::builtin("stoop", pose)));
    EngineAnimation engineWalk = copyKeys(walk), enginePose = copyKeys(pose);
    CEntityComponentRef<Models::IAnimation> ew(&engineWalk), ep(&enginePose);
    CWarping warping;
    CHECK(Succeeded(warping.init(ew, ep)));
    QUATERNION before{}, after{}, q{};
    CHECK(Succeeded(warping.getRotation(7, &before, 2.5f)));
    // (#26, 6) the engine re-keys its animation: the adapter's own reads see
    // it at once, and the next init reads the new keys
    for (QUATERNION& k : engineWalk.tracks[7].rotations) k = QUATERNION{0, 0, 0, 1};
    engineWalk.setTime(0.4f);
    CHECK(Succeeded(engineWalk.getRotation(7, &q)) && same(q, QUATERNION{0, 0, 0, 1}, 1e-6f));
    CHECK(Succeeded(warping.init(ew, ep)));
    CHECK(Succeeded(warping.getRotation(7, &after, 2.5f)) && same(after, QUATERNION{0, 0, 0, 1}, 1e-6f));
    CHECK(!same(before, after, 1e-3f));
    // (#26, 10) SampleAnimation into data initA sized samples its samples from
    // m_WarpStartTime (the original's); into data not sized it sizes it by
    // the window (the original samples nothing: a stated difference)
    {
        CWarping helper;
        CMorphData sized, unsized;
        CEntityComponentRef<Models::IAnimation> wr(&walk);
        sized.initA(wr, 2.0f);
        CHECK(Succeeded(helper.SampleAnimation(sized, wr)) && sized.m_noSamples == 31);
        CHECK(std::fabs(sized.m_pBoneSampleArray[0].pRotKeys[30].time - 4.0f) < 1e-5f);
        CHECK(Succeeded(helper.SampleAnimation(unsized, wr)) && unsized.m_noSamples == 61);
        CMorphData wrong;
        wrong.initB(4.0f, 15, 20);
        CHECK(helper.SampleAnimation(wrong, wr) == IE_E_MISMATCH);
    }
    // (#26, 11) before the first key and after the last the adapter holds
    // them, as the original's animation does (it does not loop)
    EngineAnimation fresh = copyKeys(walk);
    fresh.setTime(-0.5f);
    QUATERNION first{}, last{};
    CHECK(Succeeded(fresh.getRotation(3, &q)));
    float t0 = 0, t1 = 0;
    fresh.getRotationKey(3, 0, t0, first);
    fresh.getRotationKey(3, fresh.getNumRotationKeys(3) - 1, t1, last);
    CHECK(same(q, first, 1e-6f));
    fresh.setTime(t1 + 5.0f);
    CHECK(Succeeded(fresh.getRotation(3, &q)) && same(q, last, 1e-6f));
    walk.setTime(-0.5f);
    QUATERNION atZero{};
    CHECK(Succeeded(walk.getRotation(3, &q)));
    walk.setTime(0.0f);
    CHECK(Succeeded(walk.getRotation(3, &atZero)) && same(q, atZero, 1e-6f));
    // keys out of order: the read says so, naming itself
    EngineAnimation unsorted = copyKeys(walk);
    std::swap(unsorted.tracks[2].times[5], unsorted.tracks[2].times[6]);
    unsorted.setTime(0.5f * (unsorted.tracks[2].times[5] + unsorted.tracks[2].times[6]));
    CHECK(unsorted.getRotation(2, &q) == IE_E_INVALIDARG);
    CHECK(std::strstr(ieLastError(), "IAnimation::getRotation") != nullptr);
    // (#26, 7) an engine whose length is a frame past its last key: the
    // original's samples loop by getLength(), the kit's too
    EngineAnimation longer = copyKeys(walk);
    longer.length = walk.getLength() + 1.0f / 30.0f;
    CEntityComponentRef<Models::IAnimation> lw(&longer);
    CWarping byLength;
    CHECK(Succeeded(byLength.init(lw, ep)));
    bool looped = true;
    for (int k = 0; k < 61; ++k) {
        float t = 2.0f + float(k) / 15.0f;
        float local = t - float(static_cast<ieInt16>(t / longer.length)) * longer.length;
        longer.setTime(local);
        QUATERNION expect{}, got{};
        CHECK(Succeeded(longer.getRotation(9, &expect)));
        CHECK(Succeeded(byLength.getRotation(9, &got, t)));
        looped = looped && same(expect, got, 1e-6f);
    }
    CHECK(looped);
}

int main() {
    mapping();
    bad_input();
    members();
    engine_adapter();
    engine_keys_as_they_are();
    sederberg();
    std::printf("port kit: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
