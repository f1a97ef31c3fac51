// A second program in the listing's style (beside Example1), compiled twice:
// against the transcription of the thesis's C++ (tests/legacy/cpp) and, with
// POSEWARP_KIT, against the port kit (include/posewarp/instinct.hpp) in
// legacy mode. Only the animations are made differently (the stand-in's key
// vectors, the kit's ClipAnimation); every call on CWarping, CMorphData and
// CSederberg is the same source. It prints every value it reads, arrays as
// well as calls, one per row:
//
//   Q label x y z w     a rotation        E label x y z   an Euler triple
//   F label v           a float           I label n       a count
//   X label             a read the original makes past an array (it throws
//                       in the transcription; the kit returns IE_E_LEGACY_BOUNDS)
//
// tests/port/compare2.cpp compares two printouts row by row.
//
// usage: program2 CMU.bvh [--clean]
// (--clean, the kit only: every CWarping in the clean mode, for the test
// that shows the comparison failing)
//
// The sequence: three CWarping alive at once (the walk under the crouch, the
// walk under the stoop with init's time warp, the run under the sad pose),
// their arrays after init, a MotionWarpUpdate loop reading all three in
// turn; re-init with another pose and with a walk of another bone count
// (CMU 01_01, 31 bones); getBlendedWarp with other schedules, zero-length
// ramps and another walk; a never-initialised CWarping used as a filter
// helper (SampleAnimation, calculateLowPass, fillQSignalArray,
// getLowPassRotation), and the filter on samples edited by hand; CSederberg
// on a warp's source and pose, on two walks and on filtered banks;
// calculateLowPass on an init's m_Source.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef POSEWARP_KIT
#include <posewarp/instinct.hpp>
#else
#include "CWarping.h"
#include "graph.h"
#include "posewarp.hpp"
#include "stand_in.hpp"
#endif

using namespace IE;

namespace {

#ifdef POSEWARP_KIT
typedef ClipAnimation Animation;
bool makeAnimation(posewarp::Clip clip, Animation& out) {
    out = ClipAnimation(std::move(clip));
    return true;
}
#else
typedef Models::IAnimation Animation;
bool makeAnimation(posewarp::Clip c, Animation& a) { return toAnimation(c, a); }
#endif

typedef CEntityComponentRef<Models::IAnimation> Ref;

void q(const std::string& label, const QUATERNION& v) {
    std::printf("Q %s %.9g %.9g %.9g %.9g\n", label.c_str(), double(v.x), double(v.y), double(v.z), double(v.w));
}
void e(const std::string& label, const EULER& v) {
    std::printf("E %s %.9g %.9g %.9g\n", label.c_str(), double(v.x), double(v.y), double(v.z));
}
void f(const std::string& label, float v) { std::printf("F %s %.9g\n", label.c_str(), double(v)); }
void n(const std::string& label, long v) { std::printf("I %s %ld\n", label.c_str(), v); }
void x(const std::string& label) { std::printf("X %s\n", label.c_str()); }
std::string at(const std::string& a, long i) { return a + "." + std::to_string(i); }

// A read of the original's: its rotation, or X where it reads past an array
// (the transcription throws; the kit returns a failure).
template <class F>
void read(const std::string& label, F call) {
    QUATERNION r{0, 0, 0, 1};
    bool ok = true;
    try {
        ieResult s = call(r);
        ok = !Failed(s);
    } catch (const std::runtime_error&) {
        ok = false;
    }
    if (ok) q(label, r);
    else x(label);
}

// Every array of a CMorphData that `levels` signal levels and `bands` band passes cover.
void dumpMorph(const std::string& tag, CMorphData& d, int levels, int bands) {
    n(tag + ".samples", d.m_noSamples);
    n(tag + ".bones", d.m_noBoneTracks);
    n(tag + ".bands", d.m_noFrequencyBands);
    f(tag + ".length", d.m_warpLength);
    n(tag + ".rate", d.m_samplingRate);
    for (int b = 0; b < d.m_noBoneTracks; ++b)
        for (int k = 0; k < d.m_noSamples; ++k) {
            std::string s = at(at(tag + ".sample", b), k);
            f(s + ".t", d.m_pBoneSampleArray[b].pRotKeys[k].time);
            q(s + ".rot", d.m_pBoneSampleArray[b].pRotKeys[k].rot);
            const VECTOR& p = d.m_pBoneSampleArray[b].pPosKeys[k].pos;
            e(s + ".pos", EULER{p.x, p.y, p.z});
        }
    for (int l = 0; l < levels; ++l)
        for (int b = 0; b < d.m_noBoneTracks; ++b)
            for (int k = 0; k < d.m_noSamples; ++k) {
                std::string s = at(at(at(tag + ".signal", l), b), k);
                f(s + ".t", d.m_pSignalArray[l].SignalBone[b].time[k]);
                e(s, d.m_pSignalArray[l].SignalBone[b].pSigEuler[k]);
            }
    for (int l = 0; l < bands; ++l)
        for (int b = 0; b < d.m_noBoneTracks; ++b)
            for (int k = 0; k < d.m_noSamples; ++k) {
                std::string s = at(at(at(tag + ".band", l), b), k);
                f(s + ".t", d.m_pBandPassArray[l].SignalBone[b].time[k]);
                e(s, d.m_pBandPassArray[l].SignalBone[b].pSigEuler[k]);
            }
}

void dumpTable(const std::string& tag, BONE_SAMPLES* t, int bones, int size) {
    n(tag + ".size", size);
    for (int b = 0; b < bones; ++b)
        for (int k = 0; k < size; ++k) {
            f(at(at(tag, b), k) + ".t", t[b].pRotKeys[k].time);
            q(at(at(tag, b), k), t[b].pRotKeys[k].rot);
        }
}

// m_pEDisplayArray and m_pQDisplayArray, `bones` x `n`.
void dumpDisplay(const std::string& tag, CWarping& w, int bones, int n) {
    for (int b = 0; b < bones; ++b)
        for (int k = 0; k < n; ++k) {
            f(at(at(tag + ".EDisplay", b), k) + ".t", w.m_pEDisplayArray[b].time[k]);
            e(at(at(tag + ".EDisplay", b), k), w.m_pEDisplayArray[b].pSigEuler[k]);
        }
    dumpTable(tag + ".QDisplay", w.m_pQDisplayArray, bones, n);
}

// What init leaves, arrays and tables.
void dumpWarping(const std::string& tag, CWarping& w) {
    f(tag + ".start", w.m_WarpStartTime);
    f(tag + ".end", w.m_WarpEndTime);
    dumpMorph(tag + ".Source", w.m_Source, 2, 1);
    dumpMorph(tag + ".BlendedAnim", w.m_BlendedAnim, 2, 1);
    dumpMorph(tag + ".Result", w.m_Result, w.m_Result.m_noFrequencyBands + 1, w.m_Result.m_noFrequencyBands);
    int bones = w.m_Result.m_noBoneTracks;
    dumpTable(tag + ".Q1Pass", w.m_pQ1PassDisplayArray, bones, w.m_Result.m_noSamples);
    if (w.m_TimeWarp) dumpTable(tag + ".QDisplay", w.m_pQDisplayArray, bones, w.m_Result.m_noSamples);
    dumpTable(tag + ".QBlended", w.m_pQBlendedWarpDisplayArray, bones, w.m_BlendedWarpSize);
}

// The kit's arithmetic for every CWarping (legacy unless --clean).
#ifdef POSEWARP_KIT
pw_mode g_mode = PW_MODE_LEGACY;
CWarping* make() { return new CWarping(g_mode); }
#else
CWarping* make() { return new CWarping(); }
#endif

struct Object {
    std::string name;
    Ref walk, pose;
    std::unique_ptr<CWarping> warping{make()};
};

// One MotionWarpUpdate of `o` at `time`: the listing's reads, each bone.
void update(Object& o, float time, int frame, int bones) {
    float length = o.walk->getLength();
    float local = length > 0 ? time - float(int(time / length)) * length : 0.0f;
    o.walk->setTime(local);
    CWarping& w = *o.warping;
    w.setTime(time, o.walk);
    std::string tag = at(o.name + ".frame", frame);
    f(tag + ".time", w.getTime());
    for (int b = 0; b < bones; ++b) {
        ieUInt16 i = ieUInt16(b);
        read(at(tag + ".getRotation", b), [&](QUATERNION& r) { return w.getRotation(i, &r, w.getTime()); });
        read(at(tag + ".get1Pass", b), [&](QUATERNION& r) { return w.get1PassRotation(i, &r, w.getTime()); });
        if (w.m_TimeWarp)
            read(at(tag + ".getMorphed", b), [&](QUATERNION& r) { return w.getMorphedRotation(i, &r, w.getTime()); });
        read(at(tag + ".getBlended", b), [&](QUATERNION& r) { return w.getBlendedWarpRotation(i, r, local); });
    }
}

bool load(const char* builtin, posewarp::Clip& out) {
    auto c = posewarp::Clip::builtin(builtin);
    if (!c) return false;
    out = std::move(c).value();
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    bool clean = argc == 3 && std::string(argv[2]) == "--clean";
    if (argc != 2 && !clean) {
        std::fprintf(stderr, "usage: program2 CMU.bvh [--clean]\n");
        return 2;
    }
#ifdef POSEWARP_KIT
    if (clean) g_mode = PW_MODE_CLEAN;
#else
    if (clean) {
        std::fprintf(stderr, "program2: --clean is the kit's (the transcription has one arithmetic)\n");
        return 2;
    }
#endif
    posewarp::Clip cw, cr, cc, cs, csad, cmuFile;
    if (!load("walk", cw) || !load("run", cr) || !load("crouch", cc) || !load("stoop", cs) || !load("sad", csad)) {
        std::fprintf(stderr, "program2: the built-ins: %s\n", posewarp::last_error().c_str());
        return 1;
    }
    auto file = posewarp::bvh::load_file(argv[1]);
    if (!file) {
        std::fprintf(stderr, "program2: %s: %s\n", argv[1], posewarp::last_error().c_str());
        return 1;
    }
    auto cmuRange = file.value().clip.range(0.0f, 9.0f);
    auto cmuPose = file.value().clip.pose_at(10.0f);
    if (!cmuRange || !cmuPose) {
        std::fprintf(stderr, "program2: %s: %s\n", argv[1], posewarp::last_error().c_str());
        return 1;
    }
    std::vector<Animation> anims(9);
    posewarp::Clip walk2, walk3;
    load("walk", walk2);
    load("walk", walk3);
    bool ok = makeAnimation(std::move(cw), anims[0]) && makeAnimation(std::move(cr), anims[1]) &&
              makeAnimation(std::move(cc), anims[2]) && makeAnimation(std::move(cs), anims[3]) &&
              makeAnimation(std::move(csad), anims[4]) && makeAnimation(std::move(cmuRange).value(), anims[5]) &&
              makeAnimation(std::move(cmuPose).value(), anims[6]) && makeAnimation(std::move(walk2), anims[7]) &&
              makeAnimation(std::move(walk3), anims[8]);
    if (!ok) {
        std::fprintf(stderr, "program2: the animations\n");
        return 1;
    }
    Ref walk(&anims[0]), run(&anims[1]), crouch(&anims[2]), stoop(&anims[3]), sad(&anims[4]), cmu(&anims[5]),
        cmuAt10(&anims[6]), walkB(&anims[7]), walkC(&anims[8]);

    try {
        // three CWarping alive at once, each with its own walk animation (setTime is the animation's)
        Object objects[3];
        objects[0].name = "A";
        objects[0].walk = walk;
        objects[0].pose = crouch;
        objects[1].name = "B";
        objects[1].walk = walkB;
        objects[1].pose = stoop;
        objects[1].warping->m_TimeWarp = true;
        objects[2].name = "C";
        objects[2].walk = run;
        objects[2].pose = sad;
        for (Object& o : objects) {
            n(o.name + ".init", Failed(o.warping->init(o.walk, o.pose)) ? 1 : 0);
            dumpWarping(o.name, *o.warping);
        }
        // the MotionWarpUpdate loop, 30 fps over 0 .. 7.5 s, the three in turn
        for (int fr = 0; fr <= 225; fr += 3)
            for (Object& o : objects) update(o, float(fr) / 30.0f, fr, 21);

        // re-init: A with another pose, C with a walk of another bone count
        objects[0].pose = sad;
        n("A.reinit", Failed(objects[0].warping->init(objects[0].walk, objects[0].pose)) ? 1 : 0);
        dumpWarping("A2", *objects[0].warping);
        objects[2].walk = cmu;
        objects[2].pose = cmuAt10;
        n("C.reinit", Failed(objects[2].warping->init(objects[2].walk, objects[2].pose)) ? 1 : 0);
        dumpWarping("C2", *objects[2].warping);
        for (int fr = 0; fr <= 270; fr += 9)
            for (Object& o : objects) update(o, float(fr) / 30.0f, 1000 + fr, o.name == "C" ? 31 : 21);

        // other schedules on C (the 9 s CMU walk: its table outlasts the search)
        struct Schedule {
            float walk1, blend1, warp, blend2;
        };
        const Schedule schedules[] = {{2.0f, 2.0f, 4.0f, 4.0f}, {2.5f, 3.0f, 4.0f, 5.5f}, {2.0f, 3.5f, 4.5f, 6.0f}};
        int s = 0;
        for (const Schedule& sc : schedules) {
            std::string tag = at("C.schedule", s++);
            n(tag, Failed(objects[2].warping->getBlendedWarp(sc.walk1, sc.blend1, sc.warp, sc.blend2, cmu)) ? 1 : 0);
            dumpTable(tag + ".QBlended", objects[2].warping->m_pQBlendedWarpDisplayArray, 31,
                      objects[2].warping->m_BlendedWarpSize);
            for (int fr = 0; fr <= 150; fr += 5) update(objects[2], float(fr) / 30.0f, 2000 + 100 * s + fr, 31);
        }
        // A's table baked again over another walk of its bone count (the run)
        n("A.otherWalk", Failed(objects[0].warping->getBlendedWarp(2.0f, 3.5f, 4.5f, 6.0f, run)) ? 1 : 0);
        dumpWarping("A3", *objects[0].warping);

        // init's steps again on arrays edited by hand (C, the CMU walk): the samples
        // getRotation reads, the signal WarpAnimPose shifts, the result calculateResultLowPass smooths
        {
            CWarping& wc = *objects[2].warping;
            for (int k = 20; k < 30; ++k) wc.m_Source.m_pBoneSampleArray[2].pRotKeys[k].rot = QUATERNION{0.0f, 0.6f, 0.0f, 0.8f};
            for (int k = 0; k < wc.m_Source.m_noSamples; ++k) wc.m_Source.m_pBandPassArray[0].SignalBone[4].pSigEuler[k].x += 0.3f;
            n("C.edited.warp", Failed(wc.WarpAnimPose()) ? 1 : 0);
            n("C.edited.smooth", Failed(wc.calculateResultLowPass(wc.m_Result)) ? 1 : 0);
            dumpMorph("C.edited.Result", wc.m_Result, 2, 1);
            dumpTable("C.edited.Q1Pass", wc.m_pQ1PassDisplayArray, 31, wc.m_Result.m_noSamples);
            for (int fr = 0; fr <= 210; fr += 7)
                for (int b = 0; b < 31; ++b) {
                    float t = float(fr) / 30.0f;
                    read(at(at("C.edited.getRotation", fr), b), [&](QUATERNION& r) { return wc.getRotation(ieUInt16(b), &r, t); });
                    read(at(at("C.edited.get1Pass", fr), b), [&](QUATERNION& r) { return wc.get1PassRotation(ieUInt16(b), &r, t); });
                }
            // the blended table baked on the edited arrays, with times out of order (the original takes them)
            n("C.edited.blend", Failed(wc.getBlendedWarp(3.0f, 2.5f, 4.0f, 5.5f, objects[2].walk)) ? 1 : 0);
            dumpTable("C.edited.QBlended", wc.m_pQBlendedWarpDisplayArray, 31, wc.m_BlendedWarpSize);
            for (int fr = 0; fr <= 150; fr += 5)
                for (int b = 0; b < 31; ++b)
                    read(at(at("C.edited.getBlended", fr), b),
                         [&](QUATERNION& r) { return wc.getBlendedWarpRotation(ieUInt16(b), r, float(fr) / 30.0f); });
        }

        // a never-initialised CWarping as a filter helper
        std::unique_ptr<CWarping> helper(make());
        helper->m_WarpStartTime = 2.0f;
        helper->m_WarpEndTime = 6.0f;
        helper->m_WarpPeriodLength = 4.0f;
        helper->m_Source.initA(walk, helper->m_WarpPeriodLength);
        helper->SampleAnimation(helper->m_Source, walk);
        helper->calculateLowPass(helper->m_Source);
        helper->fillQSignalArray(helper->m_Source);
        int bands = helper->m_Source.m_noFrequencyBands;
        dumpMorph("H.Source", helper->m_Source, bands, bands);
        // calculateLowPass's band sum, left in the display arrays
        dumpDisplay("H", *helper, 21, 61);
        for (int fr = 0; fr <= 210; fr += 7) {
            helper->setTime(float(fr) / 30.0f, walk);
            for (int k = 0; k < bands; ++k)
                for (int b = 0; b < 21; ++b)
                    read(at(at(at("H.lowPass", fr), k), b), [&](QUATERNION& r) {
                        return helper->getLowPassRotation(ieUInt16(b), r, ieUInt16(k), helper->getTime());
                    });
        }

        // samples edited by hand before the filter: calculateLowPass reads the array
        CMorphData edited;
        edited.initA(walk, 4.0f);
        helper->SampleAnimation(edited, walk);
        for (int k = 10; k < 20; ++k) edited.m_pBoneSampleArray[3].pRotKeys[k].rot = QUATERNION{0.6f, 0.0f, 0.0f, 0.8f};
        helper->calculateLowPass(edited);
        dumpMorph("E", edited, edited.m_noFrequencyBands, edited.m_noFrequencyBands);

        // CSederberg on a warp's source and pose, and on two walks' samples
        CMorphData r1;
        r1.initB(4.0f, 15, 21);
        CSederberg s1(objects[0].warping->m_Source, objects[0].warping->m_BlendedAnim, r1, 2.0f, 6.0f);
        dumpMorph("S1", r1, 0, 1);
        n("S1.path", long(s1.m_vPathResult.size()));
        for (size_t k = 0; k < s1.m_vPathResult.size(); ++k) f(at("S1.path.y", long(k)), s1.m_vPathResult[k].y);
        CMorphData d1, d2, r2;
        d1.initA(walk, 4.0f);
        d2.initA(run, 4.0f);
        r2.initB(4.0f, 15, 21);
        helper->SampleAnimation(d1, walk);
        helper->SampleAnimation(d2, run);
        helper->convertAnimToEulers(d1);
        helper->convertAnimToEulers(d2);
        CSederberg s2(d1, d2, r2, 2.0f, 6.0f);
        dumpMorph("S2", r2, 0, 1);

        // CSederberg on filtered banks: every band of each
        CMorphData f1, f2, r3;
        f1.initA(walk, 4.0f);
        f2.initA(run, 4.0f);
        r3.initB(4.0f, 15, 21);
        helper->SampleAnimation(f1, walk);
        helper->SampleAnimation(f2, run);
        helper->calculateLowPass(f1);
        helper->calculateLowPass(f2);
        dumpMorph("F1", f1, f1.m_noFrequencyBands, f1.m_noFrequencyBands);
        dumpMorph("F2", f2, f2.m_noFrequencyBands, f2.m_noFrequencyBands);
        CSederberg s3(f1, f2, r3, 2.0f, 6.0f);
        dumpMorph("S3", r3, 0, r3.m_noFrequencyBands);

        // calculateLowPass on an init's m_Source (its band count is 1 after convertAnimToEulers)
        CWarping& wa = *objects[1].warping;
        wa.calculateLowPass(wa.m_Source);
        n("B.Source.afterLowPass.bands", wa.m_Source.m_noFrequencyBands);
        dumpMorph("B.Source.afterLowPass", wa.m_Source, 2, 1);
        // which leaves B's m_pQDisplayArray the band sum: getMorphedRotation reads it
        dumpDisplay("B.afterLowPass", wa, 21, 61);
        for (int fr = 0; fr <= 210; fr += 7)
            for (int b = 0; b < 21; ++b)
                read(at(at("B.afterLowPass.getMorphed", fr), b),
                     [&](QUATERNION& r) { return wa.getMorphedRotation(ieUInt16(b), &r, float(fr) / 30.0f); });
        // the filtered time-warp flow's last steps on A's result, then its shifted signal again
        CWarping& w0 = *objects[0].warping;
        w0.eulerSumMorphed();
        dumpDisplay("A.summed", w0, 21, 61);
        w0.fillNonFilteredTimeWarpQDisplayArray();
        for (int fr = 0; fr <= 210; fr += 7)
            for (int b = 0; b < 21; ++b)
                read(at(at("A.nonFiltered.getMorphed", fr), b),
                     [&](QUATERNION& r) { return w0.getMorphedRotation(ieUInt16(b), &r, float(fr) / 30.0f); });
    } catch (const std::exception& ex) {
        std::fprintf(stderr, "program2: %s\n", ex.what());
        return 1;
    }
#ifndef POSEWARP_KIT
    arena_free_all();
#endif
    return 0;
}
