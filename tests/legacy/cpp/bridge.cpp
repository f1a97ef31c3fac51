#include "bridge.h"

#include <memory>
#include <mutex>

#include "CWarping.h"
#include "graph.h"
#include "posewarp-legacy/src/lib.rs.h"

namespace legacy {
using namespace IE;

namespace {
std::mutex g_lock;  // the transcription's arena is global

// Frees the arena when a run ends, by return or by exception.
struct RunScope {
    std::lock_guard<std::mutex> lock{g_lock};
    ~RunScope() { arena_free_all(); }
};

std::unique_ptr<Models::IAnimation> animation(const ClipData& c) {
    auto a = std::make_unique<Models::IAnimation>();
    for (const Track& t : c.tracks) {
        std::vector<Models::IAnimation::RotKey> r;
        for (const RotKey& k : t.rotations) r.push_back({k.time, QUATERNION{k.x, k.y, k.z, k.w}});
        std::vector<Models::IAnimation::PosKey> p;
        for (const PosKey& k : t.positions) p.push_back({k.time, VECTOR{k.x, k.y, k.z}});
        if (r.empty()) throw std::runtime_error("a track with no rotation keys");
        a->rot.push_back(std::move(r));
        a->pos.push_back(std::move(p));
    }
    if (a->rot.empty()) throw std::runtime_error("a clip with no bones");
    return a;
}

RotKey key(const ROT_KEY& k) { return RotKey{k.time, k.rot.x, k.rot.y, k.rot.z, k.rot.w}; }
RotKey key(float t, const QUATERNION& q) { return RotKey{t, q.x, q.y, q.z, q.w}; }

void push_signal(rust::Vec<float>& out, const SIGNAL& s, int bones, int samples) {
    for (int b = 0; b < bones; ++b)
        for (int i = 0; i < samples; ++i) {
            out.push_back(s.SignalBone[b].pSigEuler[i].x);
            out.push_back(s.SignalBone[b].pSigEuler[i].y);
            out.push_back(s.SignalBone[b].pSigEuler[i].z);
        }
}
}  // namespace

namespace {
InitOutput init_output(const ClipData& walk, const ClipData& pose, rust::Slice<const float> times,
                       rust::Slice<const float> blended_times, bool time_warp);
}

InitOutput run_init(const ClipData& walk, const ClipData& pose, rust::Slice<const float> times,
                    rust::Slice<const float> blended_times) {
    return init_output(walk, pose, times, blended_times, false);
}

InitOutput run_init_timewarp(const ClipData& walk, const ClipData& pose, rust::Slice<const float> times,
                             rust::Slice<const float> blended_times) {
    return init_output(walk, pose, times, blended_times, true);
}

namespace {
InitOutput init_output(const ClipData& walk, const ClipData& pose, rust::Slice<const float> times,
                       rust::Slice<const float> blended_times, bool time_warp) {
    RunScope scope;
    gridInfo.str("");
    auto wa = animation(walk);
    auto pa = animation(pose);
    if (wa->getNumBones() != pa->getNumBones()) throw std::runtime_error("walk and pose bone counts differ");
    auto w = std::make_unique<CWarping>();
    w->m_TimeWarp = time_warp;
    CEntityComponentRef<Models::IAnimation> walkRef(wa.get()), poseRef(pa.get());
    w->init(walkRef, poseRef);

    InitOutput o;
    int bones = w->m_Source.m_noBoneTracks, n = w->m_Source.m_noSamples;
    o.bones = bones;
    o.samples = n;
    for (int b = 0; b < bones; ++b)
        for (int i = 0; i < n; ++i) o.source_samples.push_back(key(w->m_Source.m_pBoneSampleArray[b].pRotKeys[i]));
    push_signal(o.source_euler, w->m_Source.m_pBandPassArray[0], bones, n);
    push_signal(o.pose_euler, w->m_BlendedAnim.m_pBandPassArray[0], bones, n);
    push_signal(o.result_euler, w->m_Result.m_pBandPassArray[0], bones, n);
    push_signal(o.one_pass_euler, w->m_Result.m_pSignalArray[1], bones, n);
    for (int b = 0; b < bones; ++b)
        for (int i = 0; i < n; ++i) o.one_pass.push_back(key(w->m_pQ1PassDisplayArray[b].pRotKeys[i]));
    o.table_len = w->m_BlendedWarpSize;
    for (int b = 0; b < bones; ++b)
        for (int i = 0; i < w->m_BlendedWarpSize; ++i)
            o.blended_table.push_back(key(w->m_pQBlendedWarpDisplayArray[b].pRotKeys[i]));
    for (int b = 0; b < bones; ++b) {
        for (float t : times) {
            QUATERNION q;
            w->getRotation(b, &q, t);
            o.get_rotation.push_back(key(t, q));
        }
        for (float t : blended_times) {
            QUATERNION r;
            w->getBlendedWarpRotation(b, r, t);
            o.blended_rotation.push_back(key(t, r));
        }
        if (time_warp)
            for (float t : times) {
                QUATERNION r;
                w->getMorphedRotation(b, &r, t);
                o.morphed_rotation.push_back(key(t, r));
            }
    }
    return o;
}

}  // namespace

FilterOutput run_filter(const ClipData& clip) {
    RunScope scope;
    auto a = animation(clip);
    auto w = std::make_unique<CWarping>();
    CEntityComponentRef<Models::IAnimation> ref(a.get());
    w->m_WarpStartTime = 2.0f;
    w->m_WarpEndTime = 6.0f;
    w->m_WarpPeriodLength = 4.0f;
    w->m_Source.initA(ref, w->m_WarpPeriodLength);
    w->SampleAnimation(w->m_Source, ref);
    CMorphData& d = w->m_Source;
    if (d.m_noFrequencyBands < 1) throw std::runtime_error("window too short for the filter");
    w->calculateLowPass(d);
    w->fillQSignalArray(d);

    FilterOutput o;
    int bones = d.m_noBoneTracks, n = d.m_noSamples, bands = d.m_noFrequencyBands;
    o.bones = bones;
    o.samples = n;
    o.bands = bands;
    for (int k = 0; k < bands; ++k) push_signal(o.low_pass, d.m_pSignalArray[k], bones, n);
    for (int k = 0; k < bands; ++k) push_signal(o.band_pass, d.m_pBandPassArray[k], bones, n);
    for (int b = 0; b < bones; ++b)
        for (int i = 0; i < n; ++i) {
            o.sum.push_back(w->m_pEDisplayArray[b].pSigEuler[i].x);
            o.sum.push_back(w->m_pEDisplayArray[b].pSigEuler[i].y);
            o.sum.push_back(w->m_pEDisplayArray[b].pSigEuler[i].z);
            o.display.push_back(key(w->m_pQDisplayArray[b].pRotKeys[i]));
        }
    for (int k = 0; k < bands; ++k)
        for (int b = 0; b < bones; ++b)
            for (int i = 0; i < n; ++i)
                o.low_pass_quats.push_back(key(w->m_pQLowPassArray[k].SignalBone[b].time[i],
                                               w->m_pQLowPassArray[k].SignalBone[b].pSigQuaternion[i]));
    return o;
}

GridOutput run_sederberg_grid(rust::Slice<const Point> down, rust::Slice<const Point> across) {
    RunScope scope;
    if (down.size() < 3 || across.size() < 3) throw std::runtime_error("CSederberg needs 3 points or more per signal");
    gridInfo.str("");
    CSederberg s;
    s.m_NoAcrossPoints = (int)across.size();
    s.m_NoDownPoints = (int)down.size();
    std::vector<MYPOINT> a(across.size()), d(down.size());
    for (size_t i = 0; i < across.size(); ++i) a[i] = MYPOINT{across[i].x, across[i].y};
    for (size_t i = 0; i < down.size(); ++i) d[i] = MYPOINT{down[i].x, down[i].y};
    s.m_pAcross = a.data();
    s.m_pDown = d.data();
    // the grid's head and tail, as the constructor makes them
    std::unique_ptr<PATH> end(new PATH()), head(new PATH());
    end->pNextNode = 0;
    head->coordinates.x = -1;
    head->coordinates.y = -1;
    head->pNextNode = end.get();
    s.m_pGridEnd = end.get();
    s.m_pGridPath = head.get();
    struct Nodes {  // frees the grid by return or by exception
        PATH*& p;
        ~Nodes() { delete[] p; }
    } nodes{s.m_pNewPathNode};
    s.findOptimalPath();

    GridOutput o;
    o.across = across.size();
    o.down = down.size();
    for (size_t k = 0; k < across.size() * down.size(); ++k) o.costs.push_back(s.m_pNewPathNode[k].cost);
    for (const MYPOINT& p : s.m_vLastPath) o.path.push_back(Point{p.x, p.y});
    for (const MYPOINT& p : s.m_vPathResult) o.result.push_back(Point{p.x, p.y});
    o.grid_info = gridInfo.str();
    return o;
}

namespace {
// A CMorphData holding just band passes of the given shape.
void bank_in(CMorphData& m, const BankData& d) {
    if (d.bones < 1 || d.samples < 3 || d.bands < 1) throw std::runtime_error("empty bank");
    size_t n = d.bones * d.samples * d.bands;
    if (d.times.size() != n || d.euler.size() != 3 * n) throw std::runtime_error("bank arrays of the wrong length");
    m.m_noBoneTracks = (int)d.bones;
    m.m_noSamples = (int)d.samples;
    m.m_noFrequencyBands = (int)d.bands;
    m.m_pBandPassArray = ieNewDataArray(SIGNAL, d.bands);
    for (size_t k = 0; k < d.bands; ++k) {
        m.m_pBandPassArray[k].SignalBone = ieNewDataArray(SIGNAL_BONE, d.bones);
        for (size_t b = 0; b < d.bones; ++b) {
            SIGNAL_BONE& s = m.m_pBandPassArray[k].SignalBone[b];
            s.time = ieNewDataArray(float, d.samples);
            s.pSigEuler = ieNewDataArray(EULER, d.samples);
            for (size_t i = 0; i < d.samples; ++i) {
                size_t at = (k * d.bones + b) * d.samples + i;
                s.time[i] = d.times[at];
                s.pSigEuler[i] = EULER{d.euler[3 * at], d.euler[3 * at + 1], d.euler[3 * at + 2]};
            }
        }
    }
}

// CSederberg(a, b, result, 2.0, 6.0) on banks; `result` takes a's shape (its
// values are overwritten). The arrays live in the run's arena.
void sederberg(const BankData& a, const BankData& b, CMorphData& result) {
    if (a.bones != b.bones || a.bands != b.bands) throw std::runtime_error("banks of different shapes");
    CMorphData ma, mb;
    bank_in(ma, a);
    bank_in(mb, b);
    bank_in(result, a);
    gridInfo.str("");
    CSederberg s(ma, mb, result, 2.0f, 6.0f);
    gridInfo.str("");
}
}  // namespace

BankData run_sederberg(const BankData& a, const BankData& b) {
    RunScope scope;
    CMorphData result;
    sederberg(a, b, result);
    BankData o{a.bones, a.samples, a.bands, {}, {}};
    for (size_t k = 0; k < a.bands; ++k)
        for (size_t bone = 0; bone < a.bones; ++bone)
            for (size_t i = 0; i < a.samples; ++i) {
                const SIGNAL_BONE& sb = result.m_pBandPassArray[k].SignalBone[bone];
                o.times.push_back(sb.time[i]);
                o.euler.push_back(sb.pSigEuler[i].x);
                o.euler.push_back(sb.pSigEuler[i].y);
                o.euler.push_back(sb.pSigEuler[i].z);
            }
    return o;
}

SumOutput run_sederberg_summed(const BankData& a, const BankData& b) {
    RunScope scope;
    auto w = std::make_unique<CWarping>();
    sederberg(a, b, w->m_Result);
    w->eulerSumMorphed();
    SumOutput o;
    o.bones = a.bones;
    o.samples = a.samples;
    for (size_t bone = 0; bone < a.bones; ++bone)
        for (size_t i = 0; i < a.samples; ++i) {
            o.sum.push_back(w->m_pEDisplayArray[bone].pSigEuler[i].x);
            o.sum.push_back(w->m_pEDisplayArray[bone].pSigEuler[i].y);
            o.sum.push_back(w->m_pEDisplayArray[bone].pSigEuler[i].z);
            o.display.push_back(key(w->m_pQDisplayArray[bone].pRotKeys[i]));
        }
    return o;
}

Euler3 convert_to_euler(RotKey q) {
    CWarping w;
    EULER e;
    w.convertToEuler(QUATERNION{q.x, q.y, q.z, q.w}, e);
    return Euler3{e.x, e.y, e.z};
}

RotKey convert_to_quaternion(Euler3 e) {
    CWarping w;
    QUATERNION q;
    w.convertToQuaternion(EULER{e.x, e.y, e.z}, q);
    return RotKey{0.0f, q.x, q.y, q.z, q.w};
}
}  // namespace legacy
