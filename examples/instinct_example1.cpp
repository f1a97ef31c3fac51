// The thesis's application, CMWApp::Example1 (appendix B), ported with the
// port kit (include/posewarp/instinct.hpp): the same calls on the same
// classes, the Instinct engine replaced by IE::ClipAnimation. It prints every
// bone's rotation for each of the seven modes at each frame:
//
//   mode frame time bone x y z w        (or: mode frame time bone FAIL code)
//
// usage: instinct_example1 [--clean] [--timewarp] [--walk builtin:NAME | FILE.bvh] [--range S,E]
//                          [--pose builtin:NAME | FILE.bvh@TIME] [--frames N] [--fps F]
//
// The default is the original's arithmetic (legacy mode) on the built-in
// walk and the "stoop" pose. docs/PORTING.md walks through this file.
#include <posewarp/instinct.hpp>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace IE;

namespace {

// Loads "builtin:NAME" or a BVH file (optionally its range S..E seconds).
ieResult loadAnimation(const std::string& spec, const char* range, ClipAnimation& out) {
    if (spec.rfind("builtin:", 0) == 0) return ClipAnimation::builtin(spec.c_str() + 8, out);
    posewarp::Result<posewarp::Loaded> l = posewarp::bvh::load_file(spec.c_str());
    if (!l) return ieResultFromStatus(l.status().code);
    posewarp::Clip clip = std::move(l.value().clip);
    if (range) {
        float s = 0, e = 0;
        if (std::sscanf(range, "%f,%f", &s, &e) != 2) return IE_E_INVALIDARG;
        posewarp::Result<posewarp::Clip> r = clip.range(s, e);
        if (!r) return ieResultFromStatus(r.status().code);
        clip = std::move(r).value();
    }
    out = ClipAnimation(std::move(clip));
    return IE_S_OK;
}

// The parts of CMWApp that Example1 uses.
class CMWApp {
public:
    CEntityComponentRef<Models::IAnimation> m_AnimWalk;
    CEntityComponentRef<Models::IAnimation> m_AnimPose;
    CWarping m_Warping;
    ieUInt16 m_NumBones = 0;  // the bones plus the "origin", bone 0
    std::vector<QUATERNION> m_pRotations;
    std::vector<VECTOR> m_pPositions;
    std::vector<ieResult> m_Results;  // ADDED: each bone's result, for the printout
    bool m_TimeWarp = false;          // ADDED: --timewarp puts init's CSederberg back (thesis 7.3)

    ieResult init(Models::IAnimation* walk, Models::IAnimation* pose, pw_mode mode) {
        m_AnimWalk = CEntityComponentRef<Models::IAnimation>(walk);
        m_AnimPose = CEntityComponentRef<Models::IAnimation>(pose);
        m_NumBones = static_cast<ieUInt16>(walk->getNumBones() + 1);
        m_pRotations.assign(m_NumBones, QUATERNION{0, 0, 0, 1});
        m_pPositions.assign(m_NumBones, VECTOR{0, 0, 0});
        m_Results.assign(m_NumBones, IE_S_OK);
        m_Warping.setMode(mode);
        m_Warping.m_TimeWarp = m_TimeWarp;
        return m_Warping.init(m_AnimWalk, m_AnimPose);
    }

    // One to one mapping between bones and animation; bone 0 is the origin.
    ieResult Example1(int operation) {
        ieUInt16 i;
        for (i = 1; i < m_NumBones; ++i) {
            ieResult r = IE_S_OK;
            switch (operation) {
                case 1:
                    // To view the walk animation:
                    m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                    r = m_AnimWalk->getRotation(i - 1, &m_pRotations[i]);
                    break;
                case 2:
                    // To view the sampled animation
                    m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                    r = m_Warping.getRotation(i - 1, &m_pRotations[i], m_Warping.getTime());
                    break;
                case 3:
                    // To view the pass band animation
                    m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                    r = m_Warping.getPassBandRotation(i - 1, &m_pRotations[i], m_Warping.getTime());
                    break;
                case 4:
                    // To view a strand of the low pass
                    m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                    r = m_Warping.getLowPassRotation(i - 1, m_pRotations[i], 3 /*Low pass band*/, m_Warping.getTime());
                    break;
                case 5:
                    // To view the pose
                    m_AnimPose->getPosition(i - 1, &m_pPositions[i]);
                    r = m_AnimPose->getRotation(i - 1, &m_pRotations[i]);
                    break;
                case 6:
                    // To view the time warped animation
                    m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                    if ((m_AnimWalk->getTime() >= 2.0f) && (m_AnimWalk->getTime() <= 6.0f)) {
                        r = m_Warping.getMorphedRotation(i - 1, &m_pRotations[i], m_Warping.getTime());
                    } else {
                        r = m_AnimWalk->getRotation(i - 1, &m_pRotations[i]);
                    }
                    break;
                case 7:
                    // to view the warped animation blended with the walk animation
                    m_AnimWalk->getPosition(i - 1, &m_pPositions[i]);
                    if ((m_AnimWalk->getLocalTime() >= 2.0f) && (m_AnimWalk->getLocalTime() <= 6.0f)) {
                        r = m_Warping.getBlendedWarpRotation(i - 1, m_pRotations[i], m_AnimWalk->getLocalTime());
                    } else {
                        r = m_AnimWalk->getRotation(i - 1, &m_pRotations[i]);
                    }
                    break;
            }
            m_Results[i] = r;
        }
        return IE_S_OK;
    }

    // What Instinct's update did before Example1: the animation's local time
    // (looped by its length) and the warp's time.
    void update(float time) {
        float length = m_AnimWalk->getLength();
        float local = length > 0 ? time - float(int(time / length)) * length : 0.0f;
        m_AnimWalk->setTime(local);
        m_AnimPose->setTime(0.0f);
        m_Warping.setTime(time, m_AnimWalk);
    }
};

int usage(const char* why) {
    std::fprintf(stderr,
                 "instinct_example1: %s\nusage: instinct_example1 [--clean] [--timewarp] [--walk builtin:NAME | FILE.bvh] "
                 "[--range S,E] [--pose builtin:NAME | FILE.bvh@TIME] [--frames N] [--fps F]\n",
                 why);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string walkSpec = "builtin:walk", poseSpec = "builtin:stoop";
    const char* range = nullptr;
    pw_mode mode = PW_MODE_LEGACY;
    bool timeWarp = false;
    int frames = 0;
    float fps = 30.0f;
    for (int a = 1; a < argc; ++a) {
        std::string s = argv[a];
        bool more = a + 1 < argc;
        if (s == "--clean") mode = PW_MODE_CLEAN;
        else if (s == "--legacy") mode = PW_MODE_LEGACY;
        else if (s == "--timewarp") timeWarp = true;
        else if (s == "--walk" && more) walkSpec = argv[++a];
        else if (s == "--range" && more) range = argv[++a];
        else if (s == "--pose" && more) poseSpec = argv[++a];
        else if (s == "--frames" && more) frames = std::atoi(argv[++a]);
        else if (s == "--fps" && more) fps = float(std::atof(argv[++a]));
        else return usage(("unknown or incomplete argument " + s).c_str());
    }
    if (!(fps > 0.0f) || frames < 0) return usage("--fps must be positive and --frames not negative");

    ClipAnimation walk, pose;
    if (Failed(loadAnimation(walkSpec, range, walk))) {
        std::fprintf(stderr, "instinct_example1: walk %s: %s\n", walkSpec.c_str(), ieLastError());
        return 1;
    }
    // a pose is a built-in, or a file read at a time: FILE.bvh@TIME
    size_t at = poseSpec.rfind('@');
    ClipAnimation poseClip;
    ieResult pr = poseSpec.rfind("builtin:", 0) == 0 || at == std::string::npos
                      ? loadAnimation(poseSpec, nullptr, pose)
                      : loadAnimation(poseSpec.substr(0, at), nullptr, poseClip);
    if (Succeeded(pr) && at != std::string::npos && poseSpec.rfind("builtin:", 0) != 0)
        pr = ClipAnimation::poseAt(poseClip, float(std::atof(poseSpec.c_str() + at + 1)), pose);
    if (Failed(pr)) {
        std::fprintf(stderr, "instinct_example1: pose %s: %s\n", poseSpec.c_str(), ieLastError());
        return 1;
    }

    CMWApp app;
    app.m_TimeWarp = timeWarp;
    ieResult r = app.init(&walk, &pose, mode);
    if (Failed(r)) {
        std::fprintf(stderr, "instinct_example1: CWarping::init: %d %s\n", r, ieLastError());
        return 1;
    }
    if (frames == 0) frames = int(walk.getLength() * fps * 1.25f) + 1;  // past the end, to show the loop
    for (int operation = 1; operation <= 7; ++operation)
        for (int f = 0; f < frames; ++f) {
            float t = float(f) / fps;
            app.update(t);
            app.Example1(operation);
            for (ieUInt16 i = 1; i < app.m_NumBones; ++i) {
                const QUATERNION& q = app.m_pRotations[i];
                if (Failed(app.m_Results[i]))
                    std::printf("%d %d %.6f %u FAIL %d\n", operation, f, double(t), unsigned(i - 1), app.m_Results[i]);
                else
                    std::printf("%d %d %.6f %u %.9g %.9g %.9g %.9g\n", operation, f, double(t), unsigned(i - 1),
                                double(q.x), double(q.y), double(q.z), double(q.w));
            }
        }
    return 0;
}
