// The reference for the ported Example1: CMWApp::Example1's seven modes run on
// the transcription of the thesis's own C++ (tests/legacy/cpp), on the same
// clips (read with posewarp's loaders, then handed to the Instinct stand-in
// key by key). Prints what examples/instinct_example1.cpp prints:
//
//   mode frame time bone x y z w        (or: mode frame time bone FAIL 0)
//
// What the listing leaves undefined is set up as the thesis's application
// would have it: with --timewarp, init runs with its commented-out CSederberg
// put back (m_TimeWarp); without, mode 6 reads the shifted result
// (fillNonFilteredTimeWarpQDisplayArray after init); and the pass band and low pass of modes 3 and 4
// come from a second CWarping sampled as init samples, then calculateLowPass +
// fillQSignalArray (init's comments name that path; its own code skips it). getPassBandRotation's search bound
// (8 * SAMPLING_RATE entries of a 61-entry array) is the array's size here.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "CWarping.h"
#include "graph.h"
#include "posewarp.hpp"
#include "stand_in.hpp"

using namespace IE;

namespace {

bool load(const std::string& spec, const char* range, posewarp::Clip& out) {
    if (spec.rfind("builtin:", 0) == 0) {
        auto c = posewarp::Clip::builtin(spec.c_str() + 8);
        if (!c) return false;
        out = std::move(c).value();
        return true;
    }
    auto l = posewarp::bvh::load_file(spec.c_str());
    if (!l) return false;
    out = std::move(l.value().clip);
    if (range) {
        float s = 0, e = 0;
        if (std::sscanf(range, "%f,%f", &s, &e) != 2) return false;
        auto r = out.range(s, e);
        if (!r) return false;
        out = std::move(r).value();
    }
    return true;
}

// getPassBandRotation as the listing writes it, its search bounded by the
// array it reads (m_pQDisplayArray, m_noSamples entries).
void passBandRotation(CWarping& w, ieUInt16 index, QUATERNION* pRot, float time) {
    ROT_KEY* keys = w.m_pQDisplayArray[index].pRotKeys;
    int n = w.m_Source.m_noSamples;
    ieInt16 low = -1, high = ieInt16(n), element;
    while ((element = (high - low) / 2) > 0) {
        if (keys[low + element].time < time) low = low + element;
        else high = low + element;
    }
    if (low == -1) {
        *pRot = keys[0].rot;
        return;
    }
    if (high == n) {
        *pRot = keys[n - 1].rot;
        return;
    }
    float sample_length = keys[low + 1].time - keys[low].time;
    float f = sample_length > 0 ? (time - keys[low].time) / sample_length : 0;
    QuatLerp(pRot, &keys[low].rot, &keys[low + 1].rot, f);
}

}  // namespace

int main(int argc, char** argv) {
    std::string walkSpec = "builtin:walk", poseSpec = "builtin:stoop";
    const char* range = nullptr;
    bool timeWarp = false;
    int frames = 0;
    float fps = 30.0f;
    for (int a = 1; a < argc; ++a) {
        std::string s = argv[a];
        bool more = a + 1 < argc;
        if (s == "--timewarp") timeWarp = true;
        else if (s == "--walk" && more) walkSpec = argv[++a];
        else if (s == "--range" && more) range = argv[++a];
        else if (s == "--pose" && more) poseSpec = argv[++a];
        else if (s == "--frames" && more) frames = std::atoi(argv[++a]);
        else if (s == "--fps" && more) fps = float(std::atof(argv[++a]));
        else {
            std::fprintf(stderr, "example1_original: unknown or incomplete argument %s\n", s.c_str());
            return 2;
        }
    }
    posewarp::Clip walkClip, poseClip;
    size_t at = poseSpec.rfind('@');
    bool poseOk;
    if (poseSpec.rfind("builtin:", 0) == 0 || at == std::string::npos) {
        poseOk = load(poseSpec, nullptr, poseClip);
    } else {
        posewarp::Clip file;
        poseOk = load(poseSpec.substr(0, at), nullptr, file);
        if (poseOk) {
            auto p = file.pose_at(float(std::atof(poseSpec.c_str() + at + 1)));
            poseOk = bool(p);
            if (poseOk) poseClip = std::move(p).value();
        }
    }
    Models::IAnimation walk, pose;
    if (!load(walkSpec, range, walkClip) || !poseOk || !toAnimation(walkClip, walk) || !toAnimation(poseClip, pose)) {
        std::fprintf(stderr, "example1_original: cannot read %s / %s: %s\n", walkSpec.c_str(), poseSpec.c_str(),
                     posewarp::last_error().c_str());
        return 1;
    }
    CEntityComponentRef<Models::IAnimation> m_AnimWalk(&walk), m_AnimPose(&pose);
    ieUInt16 m_NumBones = ieUInt16(walk.getNumBones() + 1);
    std::vector<QUATERNION> m_pRotations(m_NumBones, QUATERNION{0, 0, 0, 1});
    std::vector<VECTOR> m_pPositions(m_NumBones, VECTOR{0, 0, 0});
    std::vector<bool> failed(m_NumBones, false);

    try {
        auto m_Warping = std::make_unique<CWarping>();
        m_Warping->m_TimeWarp = timeWarp;
        m_Warping->init(m_AnimWalk, m_AnimPose);
        // without the time warp, init leaves the array getMorphedRotation reads
        // unset; it is then the shifted result (WarpAnimPose's), unsmoothed
        if (!timeWarp) m_Warping->fillNonFilteredTimeWarpQDisplayArray();
        // modes 3 and 4: init's sampling, then the filter where init converts
        // (convertAnimToEulers sets the band count to 1; calculateLowPass is
        // the filtered path init's comment names)
        auto filtered = std::make_unique<CWarping>();
        filtered->m_WarpStartTime = 2.0f;
        filtered->m_WarpEndTime = 6.0f;
        filtered->m_WarpPeriodLength = 4.0f;
        filtered->m_Source.initA(m_AnimWalk, filtered->m_WarpPeriodLength);
        filtered->SampleAnimation(filtered->m_Source, m_AnimWalk);
        filtered->calculateLowPass(filtered->m_Source);
        filtered->fillQSignalArray(filtered->m_Source);

        if (frames == 0) frames = int(walk.getLength() * fps * 1.25f) + 1;
        for (int operation = 1; operation <= 7; ++operation)
            for (int f = 0; f < frames; ++f) {
                float t = float(f) / fps;
                float length = m_AnimWalk->getLength();
                float local = length > 0 ? t - float(int(t / length)) * length : 0.0f;
                m_AnimWalk->setTime(local);
                m_AnimPose->setTime(0.0f);
                m_Warping->setTime(t, m_AnimWalk);
                filtered->setTime(t, m_AnimWalk);
                for (ieUInt16 i = 1; i < m_NumBones; ++i) {
                    failed[i] = false;
                    try {
                        switch (operation) {
                            case 1:
                                m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                                m_AnimWalk->getRotation(i - 1, &m_pRotations[i]);
                                break;
                            case 2:
                                m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                                m_Warping->getRotation(i - 1, &m_pRotations[i], m_Warping->getTime());
                                break;
                            case 3:
                                m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                                passBandRotation(*filtered, i - 1, &m_pRotations[i], filtered->getTime());
                                break;
                            case 4:
                                m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                                filtered->getLowPassRotation(i - 1, m_pRotations[i], 3, filtered->getTime());
                                break;
                            case 5:
                                m_AnimPose->getPosition(i - 1, &m_pPositions[i]);
                                m_AnimPose->getRotation(i - 1, &m_pRotations[i]);
                                break;
                            case 6:
                                m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                                if ((m_AnimWalk->getTime() >= 2.0f) && (m_AnimWalk->getTime() <= 6.0f))
                                    m_Warping->getMorphedRotation(i - 1, &m_pRotations[i], m_Warping->getTime());
                                else
                                    m_AnimWalk->getRotation(i - 1, &m_pRotations[i]);
                                break;
                            case 7:
                                m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                                if ((m_AnimWalk->getLocalTime() >= 2.0f) && (m_AnimWalk->getLocalTime() <= 6.0f))
                                    m_Warping->getBlendedWarpRotation(i - 1, m_pRotations[i],
                                                                      m_AnimWalk->getLocalTime());
                                else
                                    m_AnimWalk->getRotation(i - 1, &m_pRotations[i]);
                                break;
                        }
                    } catch (const std::runtime_error&) {
                        failed[i] = true;  // the original reads past an array here
                    }
                }
                for (ieUInt16 i = 1; i < m_NumBones; ++i) {
                    const QUATERNION& q = m_pRotations[i];
                    if (failed[i])
                        std::printf("%d %d %.6f %u FAIL 0\n", operation, f, double(t), unsigned(i - 1));
                    else
                        std::printf("%d %d %.6f %u %.9g %.9g %.9g %.9g\n", operation, f, double(t), unsigned(i - 1),
                                    double(q.x), double(q.y), double(q.z), double(q.w));
                }
            }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "example1_original: the original failed: %s\n", e.what());
        return 1;
    }
    arena_free_all();
    return 0;
}
