// posewarp/instinct.hpp: the port kit for code written against the thesis's
// classes (appendix B, the Instinct engine): IE::CWarping, IE::CMorphData and
// IE::CSederberg with the original's names, signatures and public members,
// whose bodies call posewarp. Header-only C++17; works with -fno-exceptions.
//
// One switch picks the arithmetic: CWarping::setMode(PW_MODE_LEGACY) (the
// default here: the numbers of the original, quirks included, checked
// against a transcription of its code) or PW_MODE_CLEAN (the corrected
// library; docs/LEGACY.md lists every difference). docs/PORTING.md has the
// steps, the mapping of ieResult codes, and what is not here and why.
//
// Animations come in through IE::Models::IAnimation: implement it over your
// engine's animation class (bone count, length, keys), or use
// IE::ClipAnimation over a posewarp clip (built-ins, BVH, glTF).
//
// Not thread-safe per object (the original's classes are not; init and
// setMode change them): one CWarping per thread, or lock around it. Reads of
// one initialised CWarping from many threads are safe (the getters write only
// their out-parameters): the posewarp handles under it follow posewarp.h's
// thread-safety rule (immutable once made, read by any number of threads).
#ifndef POSEWARP_INSTINCT_HPP
#define POSEWARP_INSTINCT_HPP

#include "../posewarp.hpp"

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace IE {

// ---- Instinct's scalar types and results ----

typedef int32_t ieResult;
typedef int16_t ieInt16;
typedef uint16_t ieUInt16;
typedef int32_t ieInt32;
typedef uint32_t ieUInt32;

/// Success.
constexpr ieResult IE_S_OK = 0;
/// A failure no other code names (and PW_PANIC: a library bug).
constexpr ieResult IE_E_FAIL = -1;
/// A NULL animation, handle or out-pointer (PW_NULL_POINTER).
constexpr ieResult IE_E_POINTER = -2;
/// Bad input data or argument: NaN, empty or unsorted keys, a bad window or
/// schedule, an unknown name (most pw_status codes; see ieResultFromStatus).
constexpr ieResult IE_E_INVALIDARG = -3;
/// A bone, band or sample index out of range (PW_INDEX_OUT_OF_RANGE, PW_BUFFER_TOO_SMALL).
constexpr ieResult IE_E_BOUNDS = -4;
/// Two inputs that do not fit: bone counts, gain counts (PW_BONE_COUNT_MISMATCH, ...).
constexpr ieResult IE_E_MISMATCH = -5;
/// Sizes past the library's limits or memory not to be had (PW_TOO_LARGE, PW_OUT_OF_MEMORY).
constexpr ieResult IE_E_OUTOFMEMORY = -6;
/// A file that could not be read or parsed (PW_IO_ERROR, PW_PARSE_ERROR).
constexpr ieResult IE_E_FILE = -7;
/// Legacy mode: input on which the original reads past its arrays (PW_LEGACY_OUT_OF_BOUNDS).
constexpr ieResult IE_E_LEGACY_BOUNDS = -8;
/// A CWarping read before a successful init.
constexpr ieResult IE_E_NOTINIT = -9;
/// A step of the original the library does not expose on its own (docs/PORTING.md).
constexpr ieResult IE_E_NOTIMPL = -10;

inline bool Failed(ieResult r) { return r < 0; }
inline bool Succeeded(ieResult r) { return r >= 0; }

/// The ieResult for a pw_status: every status has one (docs/PORTING.md's table).
inline ieResult ieResultFromStatus(pw_status s) {
    switch (s) {
        case PW_OK: return IE_S_OK;
        case PW_NULL_POINTER: return IE_E_POINTER;
        case PW_INVALID_ARGUMENT:
        case PW_NO_BONES:
        case PW_EMPTY_TRACK:
        case PW_UNSORTED_KEYS:
        case PW_NON_FINITE:
        case PW_ZERO_QUATERNION:
        case PW_INVALID_SAMPLE_RATE:
        case PW_INVALID_WINDOW:
        case PW_INVALID_SCHEDULE:
        case PW_INVALID_HIERARCHY:
        case PW_UNKNOWN_NAME:
        case PW_WINDOW_TOO_SHORT:
        case PW_INVALID_WEIGHT: return IE_E_INVALIDARG;
        case PW_INDEX_OUT_OF_RANGE:
        case PW_BUFFER_TOO_SMALL: return IE_E_BOUNDS;
        case PW_BONE_COUNT_MISMATCH:
        case PW_UNMATCHED_BONES:
        case PW_GAIN_COUNT_MISMATCH:
        case PW_COUNT_MISMATCH: return IE_E_MISMATCH;
        case PW_TOO_LARGE:
        case PW_OUT_OF_MEMORY: return IE_E_OUTOFMEMORY;
        case PW_PARSE_ERROR:
        case PW_IO_ERROR: return IE_E_FILE;
        case PW_LEGACY_OUT_OF_BOUNDS: return IE_E_LEGACY_BOUNDS;
        case PW_PANIC: return IE_E_FAIL;
    }
    return IE_E_FAIL;  // a status newer than this header
}

namespace detail {
/// Where the library's list calls put a length the kit does not read: its
/// buffers are sized from the counts it already holds.
inline size_t* length() {
    thread_local size_t n = 0;
    return &n;
}
inline std::string& lastError() {
    thread_local std::string message;
    return message;
}
/// Records the library's message for `s` and maps it.
/// The kit method the calling thread is in (the outermost), for messages.
inline const char*& currentMethod() {
    thread_local const char* name = nullptr;
    return name;
}
/// Names the kit method for the messages of the library calls it makes.
struct Method {
    bool outer;
    explicit Method(const char* name) : outer(currentMethod() == nullptr) {
        if (outer) currentMethod() = name;
    }
    ~Method() {
        if (outer) currentMethod() = nullptr;
    }
    Method(const Method&) = delete;
    Method& operator=(const Method&) = delete;
};
inline ieResult fail(pw_status s) {
    std::string m = posewarp::last_error();
    // the library's message names its C function: name the method called instead
    size_t k = m.find(": ");
    if (currentMethod() && m.rfind("pw_", 0) == 0 && k != std::string::npos) m = currentMethod() + m.substr(k);
    lastError() = m;
    return ieResultFromStatus(s);
}
/// Records a kit message.
inline ieResult fail(ieResult r, const char* message) {
    lastError() = message;
    return r;
}
/// An animation whose clip() gave NULL: the method's name before what the
/// animation said (clip() records why its keys were refused).
inline ieResult noClip(const char* method) {
    std::string why = lastError().empty() ? "its clip() gave NULL" : lastError();
    lastError() = std::string(method) + ": " + why;
    return IE_E_INVALIDARG;
}
}  // namespace detail

/// What the last failing call of this thread said (the library's message, or the kit's).
inline const char* ieLastError() { return detail::lastError().c_str(); }

// ---- the original's value types (common.h), same fields and layout ----

struct QUATERNION {
    float x, y, z, w;
};
struct VECTOR {
    float x, y, z;
};
/// x pitch, y heading, z bank (the original's order; posewarp.h's pw_euler).
struct EULER {
    float x, y, z;
};
struct POS_KEY {
    float time;
    VECTOR pos;
};
struct ROT_KEY {
    float time;
    QUATERNION rot;
};
struct BONE_SAMPLES {
    ROT_KEY* pRotKeys;
    POS_KEY* pPosKeys;
};
struct SIGNAL_BONE {
    float* time;
    EULER* pSigEuler;
};
struct SIGNAL {
    SIGNAL_BONE* SignalBone;
};
struct QSIGNAL_BONE {
    float* time;
    QUATERNION* pSigQuaternion;
};
struct QSIGNAL {
    QSIGNAL_BONE* SignalBone;
};

namespace detail {
inline pw_quat pw(const QUATERNION& q) { return pw_quat{q.x, q.y, q.z, q.w}; }
/// The original's convertToEuler (Dunn and Parberry's, in floats; pitch
/// set to +-pi/2 times its sine in gimbal lock).
inline EULER legacyEuler(const QUATERNION& q) {
    EULER r{};
    float sp = -2.0f * (q.y * q.z - q.w * q.x);
    if (std::fabs(sp) > 0.9999f) {
        r.x = 1.570796f * sp;
        r.y = std::atan2(-q.x * q.z + q.w * q.y, 0.5f - q.y * q.y - q.z * q.z);
        r.z = 0.0f;
    } else {
        r.x = std::asin(sp);
        r.y = std::atan2(q.x * q.z + q.w * q.y, 0.5f - q.x * q.x - q.y * q.y);
        r.z = std::atan2(q.x * q.y + q.w * q.z, 0.5f - q.x * q.x - q.z * q.z);
    }
    return r;
}
/// The original's QuatLerp: shortest-arc normalised LERP.
inline QUATERNION quatLerp(const QUATERNION& a, const QUATERNION& b, float t) {
    float d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
    float s = d < 0.0f ? -1.0f : 1.0f;
    QUATERNION r{a.x + (s * b.x - a.x) * t, a.y + (s * b.y - a.y) * t, a.z + (s * b.z - a.z) * t,
                 a.w + (s * b.w - a.w) * t};
    float l = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
    return QUATERNION{r.x / l, r.y / l, r.z / l, r.w / l};
}
inline QUATERNION ie(const pw_quat& q) { return QUATERNION{q.x, q.y, q.z, q.w}; }
inline VECTOR ie(const pw_vec3& v) { return VECTOR{v.x, v.y, v.z}; }
}  // namespace detail

/// Instinct's component reference, reduced to what the original's code does
/// with one: point at an animation (not owned).
template <class T>
class CEntityComponentRef {
public:
    CEntityComponentRef() = default;
    explicit CEntityComponentRef(T* p) : m_p(p) {}
    T* operator->() const { return m_p; }
    T& operator*() const { return *m_p; }
    T* get() const { return m_p; }
    bool isValid() const { return m_p != nullptr; }

private:
    T* m_p = nullptr;
};

namespace Models {
/// The animation the original's classes take. Implement the six key
/// functions over your engine's animation class. CWarping copies the keys
/// into a posewarp clip at every init, getBlendedWarp and SampleAnimation
/// (so an animation the engine re-keys is seen by the next of them, as the
/// original reads its animations then); Instinct's stateful reads (setTime,
/// then getRotation / getPosition) read the keys themselves at each call (a
/// pass over an engine's keys, checking their order; a binary search over
/// a posewarp clip's), held at the first and last key outside them
/// (shortest-arc normalised LERP between, as the original's QuatLerp).
class IAnimation {
public:
    virtual ~IAnimation() = default;
    virtual ieUInt16 getNumBones() const = 0;
    /// Seconds (the original loops its sample times by it: the clip the kit
    /// builds ends there, its keys past it dropped and the value there added).
    virtual float getLength() const = 0;
    virtual ieUInt32 getNumRotationKeys(ieUInt16 bone) const = 0;
    virtual ieResult getRotationKey(ieUInt16 bone, ieUInt32 key, float& time, QUATERNION& rot) const = 0;
    /// 0 for a bone without translation.
    virtual ieUInt32 getNumPositionKeys(ieUInt16 bone) const = 0;
    virtual ieResult getPositionKey(ieUInt16 bone, ieUInt32 key, float& time, VECTOR& pos) const = 0;
    /// A posewarp clip that already holds this animation, or NULL (the kit
    /// then builds one from the keys). ClipAnimation returns its own.
    virtual const pw_clip* getClip() const { return nullptr; }

    ieResult setTime(float time) {
        m_time = time;
        return IE_S_OK;
    }
    float getTime() const { return m_time; }
    float getLocalTime() const { return m_time; }
    /// Rotation of `bone` at the time set, from the keys as they are now,
    /// held before the first and after the last.
    ieResult getRotation(ieUInt16 bone, QUATERNION* out) const {
        if (!out) return detail::fail(IE_E_POINTER, "IAnimation::getRotation: out is NULL");
        if (bone >= getNumBones()) return detail::fail(IE_E_BOUNDS, "IAnimation::getRotation: bone out of range");
        // a posewarp clip's keys are sorted already: searched, not scanned
        return live(getNumRotationKeys(bone), "IAnimation::getRotation", out,
                    [&](ieUInt32 k, float& t, QUATERNION& v) { return getRotationKey(bone, k, t, v); }, true,
                    getClip() != nullptr);
    }
    /// Position of `bone` at the time set, as getRotation; (0, 0, 0) for a
    /// bone without translation keys.
    ieResult getPosition(ieUInt16 bone, VECTOR* out) const {
        if (!out) return detail::fail(IE_E_POINTER, "IAnimation::getPosition: out is NULL");
        if (bone >= getNumBones()) return detail::fail(IE_E_BOUNDS, "IAnimation::getPosition: bone out of range");
        if (getNumPositionKeys(bone) == 0) {
            *out = VECTOR{0, 0, 0};
            return IE_S_OK;
        }
        // positions as quaternions with w 0: the same search, a plain LERP
        QUATERNION q{};
        ieResult r = live(getNumPositionKeys(bone), "IAnimation::getPosition", &q,
                          [&](ieUInt32 k, float& t, QUATERNION& v) {
                              VECTOR p{};
                              ieResult g = getPositionKey(bone, k, t, p);
                              v = QUATERNION{p.x, p.y, p.z, 0.0f};
                              return g;
                          }, false, getClip() != nullptr);
        if (Succeeded(r)) *out = VECTOR{q.x, q.y, q.z};
        return r;
    }

    /// This animation as a posewarp clip: ClipAnimation's own, or one built
    /// from the keys (kept until refreshClip() or the next init that reads
    /// this animation), or NULL with ieLastError() set when the keys are refused.
    const pw_clip* clip() const {
        if (const pw_clip* c = getClip()) return c;
        if (!m_cache) {
            posewarp::Clip built;
            if (Failed(buildClip(built))) return nullptr;
            m_cache = std::make_shared<posewarp::Clip>(std::move(built));
        }
        return m_cache->get();
    }
    /// Drops the clip built from the keys: the next clip() reads them again.
    void refreshClip() const { m_cache.reset(); }
    /// Who owns the clip clip() gave (NULL for ClipAnimation's own): a
    /// CWarping keeps it while it uses the clip, whatever refreshes follow.
    std::shared_ptr<const posewarp::Clip> clipOwner() const { return m_cache; }

private:
    /// The keys' value at the time set: one pass over the keys (each
    /// strictly after the one before, else IE_E_INVALIDARG, as init says of
    /// them), the value held before the first and after the last, else
    /// QuatLerp (or a LERP, `rotation` false) between the two around it.
    template <class Key>
    ieResult live(ieUInt32 n, const char* method, QUATERNION* out, Key key, bool rotation = true,
                  bool sorted = false) const {
        auto bad = [&](const char* why) { return detail::fail(IE_E_INVALIDARG, (std::string(method) + ": " + why).c_str()); };
        if (n == 0) return bad("the bone has no keys");
        if (!std::isfinite(m_time)) return bad("the time set is not finite");
        if (sorted) {
            // keys known sorted (a posewarp clip's): a binary search, as the original's animation reads
            float ta = 0, tb = 0;
            QUATERNION qa{}, qb{};
            if (Failed(key(0, ta, qa)) || Failed(key(n - 1, tb, qb))) return bad("a key could not be read");
            if (m_time <= ta || n == 1) return *out = qa, IE_S_OK;
            if (m_time >= tb) return *out = qb, IE_S_OK;
            ieUInt32 lo = 0, hi = n - 1;  // ta <= m_time < tb
            while (hi - lo > 1) {
                ieUInt32 mid = lo + (hi - lo) / 2;
                float tm = 0;
                QUATERNION qm{};
                if (Failed(key(mid, tm, qm))) return bad("a key could not be read");
                if (tm <= m_time) lo = mid, ta = tm, qa = qm;
                else hi = mid, tb = tm, qb = qm;
            }
            float f = (m_time - ta) / (tb - ta);
            if (rotation) *out = detail::quatLerp(qa, qb, f);
            else *out = QUATERNION{qa.x + (qb.x - qa.x) * f, qa.y + (qb.y - qa.y) * f, qa.z + (qb.z - qa.z) * f, 0.0f};
            return IE_S_OK;
        }
        float tp = 0, tk = 0, t0 = 0, t1 = 0;
        QUATERNION qp{}, qk{}, q0{}, q1{};
        bool found = false;
        for (ieUInt32 k = 0; k < n; ++k) {
            if (Failed(key(k, tk, qk))) return bad("a key could not be read");
            if (!std::isfinite(tk)) return bad("a key time is not finite");
            if (k > 0 && !(tk > tp)) return bad("a key not strictly after the one before (keys unsorted)");
            if (!found && k > 0 && m_time < tk) found = true, t0 = tp, q0 = qp, t1 = tk, q1 = qk;
            tp = tk;
            qp = qk;
        }
        QUATERNION first{};
        float tf = 0;
        key(0, tf, first);
        if (m_time <= tf) {
            *out = first;
            return IE_S_OK;
        }
        if (!found) {
            *out = qp;  // past the last key
            return IE_S_OK;
        }
        float f = (m_time - t0) / (t1 - t0);
        if (rotation) *out = detail::quatLerp(q0, q1, f);
        else *out = QUATERNION{q0.x + (q1.x - q0.x) * f, q0.y + (q1.y - q0.y) * f, q0.z + (q1.z - q0.z) * f, 0.0f};
        return IE_S_OK;
    }
    ieResult buildClip(posewarp::Clip& out) const {
        ieUInt16 bones = getNumBones();
        float length = getLength();
        std::vector<std::vector<pw_rotation_key>> rot(bones);
        std::vector<std::vector<pw_position_key>> pos(bones);
        std::vector<pw_track> tracks(bones);
        for (ieUInt16 b = 0; b < bones; ++b) {
            ieUInt32 nr = getNumRotationKeys(b), np = getNumPositionKeys(b);
            if (nr > PW_MAX_KEYS_PER_TRACK || np > PW_MAX_KEYS_PER_TRACK)
                return detail::fail(IE_E_OUTOFMEMORY, "IAnimation: more keys than PW_MAX_KEYS_PER_TRACK");
            rot[b].resize(nr);
            pos[b].resize(np);
            for (ieUInt32 k = 0; k < nr; ++k) {
                QUATERNION q{};
                if (Failed(getRotationKey(b, k, rot[b][k].time, q)))
                    return detail::fail(IE_E_FAIL, "IAnimation: getRotationKey failed");
                rot[b][k].rotation = detail::pw(q);
            }
            for (ieUInt32 k = 0; k < np; ++k) {
                VECTOR p{};
                if (Failed(getPositionKey(b, k, pos[b][k].time, p)))
                    return detail::fail(IE_E_FAIL, "IAnimation: getPositionKey failed");
                pos[b][k].position = pw_vec3{p.x, p.y, p.z};
            }
        }
        // the original loops by getLength(): a clip that ends there (keys
        // past it dropped, the keys' value there added at it)
        if (std::isfinite(length) && length > 0.0f) {
            for (ieUInt16 b = 0; b < bones; ++b) {
                if (Failed(endAt(rot[b], length, "IAnimation::getRotation", [&](QUATERNION* o) { return getRotation(b, o); })))
                    return IE_E_INVALIDARG;
                if (!pos[b].empty() && Failed(endAt(pos[b], length, "IAnimation::getPosition", [&](VECTOR* o) {
                        return getPosition(b, o);
                    })))
                    return IE_E_INVALIDARG;
            }
        }
        for (ieUInt16 b = 0; b < bones; ++b)
            tracks[b] = pw_track{rot[b].data(), rot[b].size(), pos[b].empty() ? nullptr : pos[b].data(), pos[b].size()};
        posewarp::Result<posewarp::Clip> c = posewarp::Clip::from_tracks(tracks);
        if (!c) return detail::fail(c.status().code);
        out = std::move(c).value();
        return IE_S_OK;
    }
    /// `keys` ending at `length`: those after it dropped, and one at it
    /// (read from the keys as getRotation reads them) when the last is before it.
    template <class K, class Read>
    ieResult endAt(std::vector<K>& keys, float length, const char* method, Read read) const {
        if (keys.empty() || keys.back().time == length) return IE_S_OK;
        float saved = m_time;
        m_time = length;
        K at = keys.back();
        at.time = length;
        ieResult r;
        if constexpr (std::is_same_v<K, pw_rotation_key>) {
            QUATERNION q{};
            r = read(&q);
            at.rotation = detail::pw(q);
        } else {
            VECTOR p{};
            r = read(&p);
            at.position = pw_vec3{p.x, p.y, p.z};
        }
        m_time = saved;
        if (Failed(r)) {
            detail::lastError() = std::string(method) + " at the animation's length: " + detail::lastError();
            return r;
        }
        while (!keys.empty() && keys.back().time >= length) keys.pop_back();
        keys.push_back(at);
        return IE_S_OK;
    }

    mutable float m_time = 0.0f;
    mutable std::shared_ptr<posewarp::Clip> m_cache;
};
}  // namespace Models

/// A ready IAnimation over a posewarp clip: a built-in, or one loaded from
/// BVH or glTF with posewarp's loaders.
class ClipAnimation : public Models::IAnimation {
public:
    ClipAnimation() = default;
    explicit ClipAnimation(posewarp::Clip clip) : m_clip(std::move(clip)) {}

    /// A built-in clip ("walk", "run", "stoop", ...) into `out`.
    static ieResult builtin(const char* name, ClipAnimation& out) {
        detail::Method method_("ClipAnimation::builtin");
        pw_clip* c = nullptr;
        pw_status s = pw_clip_builtin(name, &c);
        if (s != PW_OK) return detail::fail(s);
        out = ClipAnimation(posewarp::Clip(c));
        return IE_S_OK;
    }
    /// A single-key pose: `clip` read at `time`.
    static ieResult poseAt(const ClipAnimation& clip, float time, ClipAnimation& out) {
        detail::Method method_("ClipAnimation::poseAt");
        pw_clip* c = nullptr;
        pw_status s = pw_clip_pose_at(clip.m_clip.get(), time, &c);
        if (s != PW_OK) return detail::fail(s);
        out = ClipAnimation(posewarp::Clip(c));
        return IE_S_OK;
    }

    ieUInt16 getNumBones() const override {
        size_t n = 0;
        return pw_clip_bone_count(m_clip.get(), &n) == PW_OK ? static_cast<ieUInt16>(n) : 0;
    }
    float getLength() const override {
        float d = 0.0f;
        return pw_clip_duration(m_clip.get(), &d) == PW_OK ? d : 0.0f;
    }
    ieUInt32 getNumRotationKeys(ieUInt16 bone) const override {
        size_t n = 0;
        return pw_clip_key_count(m_clip.get(), bone, &n) == PW_OK ? static_cast<ieUInt32>(n) : 0;
    }
    ieResult getRotationKey(ieUInt16 bone, ieUInt32 key, float& time, QUATERNION& rot) const override {
        float t = 0.0f;
        pw_quat q{};
        pw_status s = pw_clip_key_time(m_clip.get(), bone, key, &t);
        if (s == PW_OK) s = pw_clip_rotation(m_clip.get(), bone, t, &q);
        if (s != PW_OK) return detail::fail(s);
        time = t;
        rot = detail::ie(q);
        return IE_S_OK;
    }
    /// Positions are read at the rotation keys' times (posewarp does not
    /// expose its position keys one by one).
    ieUInt32 getNumPositionKeys(ieUInt16 bone) const override {
        bool has = false;
        if (pw_clip_has_positions(m_clip.get(), bone, &has) != PW_OK || !has) return 0;
        return getNumRotationKeys(bone);
    }
    ieResult getPositionKey(ieUInt16 bone, ieUInt32 key, float& time, VECTOR& pos) const override {
        float t = 0.0f;
        pw_vec3 p{};
        pw_status s = pw_clip_key_time(m_clip.get(), bone, key, &t);
        if (s == PW_OK) s = pw_clip_position(m_clip.get(), bone, t, &p);
        if (s != PW_OK) return detail::fail(s);
        time = t;
        pos = detail::ie(p);
        return IE_S_OK;
    }
    const pw_clip* getClip() const override { return m_clip.get(); }
    const posewarp::Clip& clipHandle() const { return m_clip; }

private:
    posewarp::Clip m_clip;
};

namespace detail {
/// The original's `setTime` loop: `t - (int16)(t / len) * len` when past the end.
inline float loopTime(float time, float length) {
    if (time > length && length > 0.0f) time = time - (static_cast<ieInt16>(time / length)) * length;
    return time;
}
}  // namespace detail

/// The original's CMorphData: a sampled animation, its Euler signals, low
/// passes and band passes, in the original's arrays (owned here; the
/// pointers stay valid until shutdown, the next fill or destruction).
class CMorphData {
public:
    CMorphData() = default;
    virtual ~CMorphData() = default;
    CMorphData(const CMorphData&) = delete;
    CMorphData& operator=(const CMorphData&) = delete;

    /// Frees every array.
    void shutdown() {
        m_handle = posewarp::MorphData();
        m_rot.clear();
        m_pos.clear();
        m_bones.clear();
        m_floats.clear();
        m_eulers.clear();
        m_signalBones.clear();
        m_signals.clear();
        m_warpLength = 0.0f;
        m_samplingRate = m_noSamples = m_noBoneTracks = m_noFrequencyBands = m_bands = 0;
        m_pBoneSampleArray = nullptr;
        m_pSignalArray = m_pBandPassArray = nullptr;
    }
    /// Sizes the arrays for `Animation` over `warpLength` seconds at 15 Hz (zeros).
    void initA(CEntityComponentRef<Models::IAnimation>& Animation, float warpLength) {
        initB(warpLength, 15, Animation.get() ? Animation->getNumBones() : 0);
    }
    /// Sizes the arrays: `(int)(warpLength * 15) + 1` samples (the original
    /// ignores `samplingRate` too), its band count, `noBoneTracks` bones.
    void initB(float warpLength, int samplingRate, int noBoneTracks) {
        (void)samplingRate;
        int samples = std::isfinite(warpLength) && warpLength >= 0.0f && warpLength * 15.0f < float(PW_MAX_SAMPLES)
                          ? static_cast<int>(warpLength * 15.0f) + 1
                          : 0;
        int bones = noBoneTracks > 0 && noBoneTracks <= PW_MAX_BONES ? noBoneTracks : 0;
        int bands = 0;
        while ((1L << (bands + 1)) <= samples) ++bands;  // the original's do-while: 2^bands <= samples
        allocate(bones, samples, bands);
        m_warpLength = warpLength;
        m_samplingRate = 15;
    }

    float m_warpLength = 0.0f;
    int m_samplingRate = 0;
    int m_noSamples = 0;
    int m_noBoneTracks = 0;
    int m_noFrequencyBands = 0;

    BONE_SAMPLES* m_pBoneSampleArray = nullptr;
    /// `m_noFrequencyBands + 1` levels (the original allocates one more than
    /// it fills): 0 the signal, k the k-th low pass.
    SIGNAL* m_pSignalArray = nullptr;
    /// `max(1, m_noFrequencyBands)` bands; after sampling, entry 0 is the signal
    /// (convertAnimToEulers), the bands after calculateLowPass / eulerBandPass.
    SIGNAL* m_pBandPassArray = nullptr;

    /// The library's sampled bank behind these arrays (NULL until filled).
    const pw_morph_data* handle() const { return m_handle.get(); }
    /// The bands the arrays have room for (m_noFrequencyBands may say fewer:
    /// convertAnimToEulers sets it to 1, as the original's does).
    int bandCount() const { return m_bands; }

    /// Takes `data` and fills the samples (with positions read from `clip`
    /// at the looped sample times when given) and band pass 0 with the signal.
    ieResult assign(posewarp::MorphData data, const pw_clip* clip = nullptr) {
        size_t bones = 0, samples = 0, bands = 0;
        pw_status s = pw_morph_data_bone_count(data.get(), &bones);
        if (s == PW_OK) s = pw_morph_data_sample_count(data.get(), &samples);
        if (s != PW_OK) return detail::fail(s);
        if (pw_morph_data_band_count(data.get(), &bands) != PW_OK) bands = 0;  // too short to filter
        pw_sample_window w{};
        if ((s = pw_morph_data_window(data.get(), &w)) != PW_OK) return detail::fail(s);
        std::vector<float> times(samples);
        if ((s = pw_morph_data_sample_times(data.get(), times.data(), times.size(), detail::length())) != PW_OK) return detail::fail(s);
        allocate(static_cast<int>(bones), static_cast<int>(samples), static_cast<int>(bands));
        m_warpLength = w.end - w.start;
        m_samplingRate = static_cast<int>(w.rate);
        float length = 0.0f;
        if (clip && pw_clip_duration(clip, &length) != PW_OK) clip = nullptr;
        for (size_t b = 0; b < bones; ++b)
            for (size_t k = 0; k < samples; ++k) {
                pw_quat q{};
                if ((s = pw_morph_data_rotation(data.get(), b, k, &q)) != PW_OK) return detail::fail(s);
                m_pBoneSampleArray[b].pRotKeys[k] = ROT_KEY{times[k], detail::ie(q)};
                pw_vec3 p{};
                if (clip && (s = pw_clip_position(clip, b, detail::loopTime(times[k], length), &p)) != PW_OK)
                    return detail::fail(s);
                m_pBoneSampleArray[b].pPosKeys[k] = POS_KEY{times[k], detail::ie(p)};
            }
        m_handle = std::move(data);
        ieResult r = fillSignal(m_pBandPassArray[0], [&](size_t b, uint32_t c, float* o, size_t n) {
            return pw_morph_data_signal(m_handle.get(), b, c, o, n, detail::length());
        });
        return r;
    }
    /// Fills `m_pSignalArray` (the signal and its low passes) from the
    /// library: `levels` of them (legacy: m_noFrequencyBands as it stands,
    /// as the original's calculateLowPass reads it), or every one the
    /// arrays have (`levels` below 0, the clean mode; the band count reset).
    ieResult fillLowPasses(int levels = -1) {
        if (!m_handle) return detail::fail(IE_E_NOTINIT, "CMorphData: no samples (SampleAnimation first)");
        if (levels < 0) m_noFrequencyBands = levels = m_bands;
        if (levels > m_bands)
            return detail::fail(IE_E_LEGACY_BOUNDS, "calculateLowPass: m_noFrequencyBands is past the arrays' levels");
        for (int k = 0; k < levels; ++k) {
            ieResult r = fillSignal(m_pSignalArray[k], [&](size_t b, uint32_t c, float* o, size_t n) {
                return pw_morph_data_low_pass_signal(m_handle.get(), b, size_t(k), c, o, n, detail::length());
            });
            if (Failed(r)) return r;
        }
        return IE_S_OK;
    }
    /// Legacy: the original's calculateLowPass levels on these arrays:
    /// level 0 the samples in m_pBoneSampleArray (as they stand, edited or
    /// not) through convertToEuler and its fix-ups (values within 1e-6 of 0
    /// set to 0; a jump past 5.6 negated; then a jump past 3.14 held at the
    /// value before), levels 1 .. `levels` - 1 the five-tap low passes with
    /// the original's edge rules. An index the original reads past the
    /// samples (windows under 4 * 2^k + 1 samples) is IE_E_LEGACY_BOUNDS.
    ieResult lowPassFromArrays(int levels) {
        if (levels < 0 || levels > m_bands || !m_pSignalArray)
            return detail::fail(IE_E_LEGACY_BOUNDS, "calculateLowPass: m_noFrequencyBands is past the arrays' levels");
        for (int i = 0; i < m_noBoneTracks; ++i) {
            float pp = 0.0f, ph = 0.0f, pb = 0.0f;
            for (int j = 0; j < m_noSamples; ++j) {
                EULER& e = m_pSignalArray[0].SignalBone[i].pSigEuler[j];
                e = detail::legacyEuler(m_pBoneSampleArray[i].pRotKeys[j].rot);
                // (the listing's order and its shared "previous" values, kept)
                auto first = [j](float v, float& prev, float zero) {
                    if (std::fabs(v - 0.0f) <= zero) v = 0.0f;
                    if (j == 0) prev = v;
                    else if (std::fabs(v - prev) > 5.6f) v = -v;
                    return v;
                };
                e.x = first(e.x, pp, 0.000001f);
                e.y = first(e.y, ph, 0.000001f);
                e.z = first(e.z, pb, 0.00001f);
                m_pSignalArray[0].SignalBone[i].time[j] = m_pBoneSampleArray[i].pRotKeys[j].time;
                auto second = [j](float& v, float& prev) {
                    float now = v;
                    if (j == 0) prev = now;
                    else if (std::fabs(prev - now) > 3.14f) {
                        v = prev;
                        prev = now;
                    }
                };
                second(e.x, pp);
                second(e.y, ph);
                second(e.z, pb);
            }
        }
        for (int k = 0; k < levels - 1; ++k)
            if (Failed(lowPassLevel(k))) return IE_E_LEGACY_BOUNDS;
        return IE_S_OK;
    }
    /// One level of the original's low pass: level k + 1 from level k.
    ieResult lowPassLevel(int k) {
        const float a = 0.375f, b = 0.25f, c = 0.0625f;
        const int n = m_noSamples;
        const double p = std::pow(2.0, k);
        const int d = static_cast<int>(p), d2 = static_cast<int>(2 * p);
        for (int j = 0; j < m_noBoneTracks; ++j) {
            const EULER* in = m_pSignalArray[k].SignalBone[j].pSigEuler;
            EULER* out = m_pSignalArray[k + 1].SignalBone[j].pSigEuler;
            for (int i = 0; i < n; ++i) {
                int idx[5];
                bool done = false;
                auto set = [&](int i0, int i1, int i2, int i3, int i4) {
                    idx[0] = i0, idx[1] = i1, idx[2] = i2, idx[3] = i3, idx[4] = i4;
                    done = true;
                };
                if (i < 2 * p && i < p) set(0, 0, i, i + d, i + d2);
                else if (i < 2 * p) {
                    if (i + 2 * p > n - 1) set(0, i - d, i, i + d, n - 1);
                    else set(0, i - d, i, i + d, i + d2);
                }
                if (i + p >= n - 1 && i + 2 * p >= n && !done) set(i - d2, i - d, i, n - 1, n - 1);
                else if (i + 2 * p >= n && !done) set(i - d2, i - d, i, n - 1, n - 1);
                if (!done) set(i - d2, i - d, i, i + d, i + d2);
                for (int t : idx)
                    if (t < 0 || t >= n)
                        return detail::fail(IE_E_LEGACY_BOUNDS, "calculateLowPass: the original reads past the samples");
                const EULER &e0 = in[idx[0]], &e1 = in[idx[1]], &e2 = in[idx[2]], &e3 = in[idx[3]], &e4 = in[idx[4]];
                out[i].x = c * e0.x + b * e1.x + a * e2.x + b * e3.x + c * e4.x;
                out[i].y = c * e0.y + b * e1.y + a * e2.y + b * e3.y + c * e4.y;
                out[i].z = c * e0.z + b * e1.z + a * e2.z + b * e3.z + c * e4.z;
                m_pSignalArray[k + 1].SignalBone[j].time[i] = m_pBoneSampleArray[j].pRotKeys[i].time;
            }
        }
        return IE_S_OK;
    }
    /// The original's eulerBandPass on these arrays: band i is level i less
    /// level i + 1 for i below m_noFrequencyBands - 1 (timed by level 0),
    /// and the last band the last level's values (its times left as they were).
    ieResult bandsFromLevels() {
        int nfb = m_noFrequencyBands;
        if (nfb < 1 || nfb > m_bands)
            return detail::fail(IE_E_LEGACY_BOUNDS, "eulerBandPass: m_noFrequencyBands is outside the arrays' bands");
        for (int i = 0; i < nfb - 1; ++i)
            for (int j = 0; j < m_noBoneTracks; ++j)
                for (int k = 0; k < m_noSamples; ++k) {
                    const EULER &a = m_pSignalArray[i].SignalBone[j].pSigEuler[k],
                                &b = m_pSignalArray[i + 1].SignalBone[j].pSigEuler[k];
                    m_pBandPassArray[i].SignalBone[j].pSigEuler[k] = EULER{a.x - b.x, a.y - b.y, a.z - b.z};
                    m_pBandPassArray[i].SignalBone[j].time[k] = m_pSignalArray[0].SignalBone[j].time[k];
                }
        for (int j = 0; j < m_noBoneTracks; ++j)
            for (int k = 0; k < m_noSamples; ++k)
                m_pBandPassArray[nfb - 1].SignalBone[j].pSigEuler[k] = m_pSignalArray[nfb - 1].SignalBone[j].pSigEuler[k];
        return IE_S_OK;
    }
    /// Fills `m_pBandPassArray` with the bands from the library.
    ieResult fillBands() {
        if (!m_handle) return detail::fail(IE_E_NOTINIT, "CMorphData: no samples (SampleAnimation first)");
        m_noFrequencyBands = m_bands;
        if (m_noFrequencyBands < 1) return detail::fail(IE_E_INVALIDARG, "CMorphData: window too short to filter");
        for (int k = 0; k < m_noFrequencyBands; ++k) {
            ieResult r = fillSignal(m_pBandPassArray[k], [&](size_t b, uint32_t c, float* o, size_t n) {
                return pw_morph_data_band_signal(m_handle.get(), b, size_t(k), c, o, n, detail::length());
            });
            if (Failed(r)) return r;
        }
        return IE_S_OK;
    }
    /// The arrays the original's init leaves in m_Result, whose band pass 0
    /// (the shifted signal) is filled: calculateResultLowPass copies it to
    /// m_pSignalArray[0], writes its low pass (`smoothed`'s signal) to
    /// m_pSignalArray[1] and the sample times to m_pBoneSampleArray; the
    /// sampled rotations and positions stay as initB left them (zeros).
    ieResult asResultOfInit(const pw_morph_data* smoothed) {
        if (m_noFrequencyBands < 1 || !m_handle) return IE_S_OK;  // a window too short for two levels
        for (int b = 0; b < m_noBoneTracks; ++b)
            for (int i = 0; i < m_noSamples; ++i) {
                m_pSignalArray[0].SignalBone[b].pSigEuler[i] = m_pBandPassArray[0].SignalBone[b].pSigEuler[i];
                m_pSignalArray[0].SignalBone[b].time[i] = m_pBandPassArray[0].SignalBone[b].time[i];
                m_pBoneSampleArray[b].pRotKeys[i] = ROT_KEY{m_pBandPassArray[0].SignalBone[b].time[i], QUATERNION{}};
                m_pBoneSampleArray[b].pPosKeys[i] = POS_KEY{};
            }
        return fillSignal(m_pSignalArray[1], [&](size_t b, uint32_t c, float* o, size_t n) {
            return pw_morph_data_signal(smoothed, b, c, o, n, detail::length());
        });
    }
    /// Overwrites band pass 0 of bone `b`, channel `c` (0 x, 1 y, 2 z) with `values`.
    void setBand0(size_t b, uint32_t c, const float* values, const float* times) {
        for (int i = 0; i < m_noSamples; ++i) {
            EULER& e = m_pBandPassArray[0].SignalBone[b].pSigEuler[i];
            (c == 0 ? e.x : c == 1 ? e.y : e.z) = values[i];
            m_pBandPassArray[0].SignalBone[b].time[i] = times[i];
        }
    }

private:
    void allocate(int bones, int samples, int bands) {
        shutdownArrays();
        m_noBoneTracks = bones;
        m_noSamples = samples;
        m_noFrequencyBands = m_bands = bands;
        size_t nb = size_t(bones), ns = size_t(samples);
        size_t levels = size_t(bands) + 1, bandArrays = bands > 0 ? size_t(bands) : 1;
        m_rot.assign(nb * ns, ROT_KEY{});
        m_pos.assign(nb * ns, POS_KEY{});
        m_bones.assign(nb, BONE_SAMPLES{});
        for (size_t b = 0; b < nb; ++b) m_bones[b] = BONE_SAMPLES{m_rot.data() + b * ns, m_pos.data() + b * ns};
        size_t tracks = (levels + bandArrays) * nb;
        m_floats.assign(tracks * ns, 0.0f);
        m_eulers.assign(tracks * ns, EULER{});
        m_signalBones.assign(tracks, SIGNAL_BONE{});
        for (size_t t = 0; t < tracks; ++t)
            m_signalBones[t] = SIGNAL_BONE{m_floats.data() + t * ns, m_eulers.data() + t * ns};
        m_signals.assign(levels + bandArrays, SIGNAL{});
        for (size_t i = 0; i < levels + bandArrays; ++i) m_signals[i] = SIGNAL{m_signalBones.data() + i * nb};
        m_pBoneSampleArray = m_bones.data();
        m_pSignalArray = m_signals.data();
        m_pBandPassArray = m_signals.data() + levels;
    }
    void shutdownArrays() {
        m_pBoneSampleArray = nullptr;
        m_pSignalArray = m_pBandPassArray = nullptr;
    }
    template <class F>
    ieResult fillSignal(SIGNAL& sig, F read) {
        std::vector<float> v(static_cast<size_t>(m_noSamples));
        for (int b = 0; b < m_noBoneTracks; ++b)
            for (uint32_t c = 0; c < 3; ++c) {
                pw_status s = read(size_t(b), c, v.data(), v.size());
                if (s != PW_OK) return detail::fail(s);
                for (int i = 0; i < m_noSamples; ++i) {
                    EULER& e = sig.SignalBone[b].pSigEuler[i];
                    (c == 0 ? e.x : c == 1 ? e.y : e.z) = v[size_t(i)];
                    sig.SignalBone[b].time[i] = m_pBoneSampleArray[b].pRotKeys[i].time;
                }
            }
        return IE_S_OK;
    }

    posewarp::MorphData m_handle;
    int m_bands = 0;
    std::vector<ROT_KEY> m_rot;
    std::vector<POS_KEY> m_pos;
    std::vector<BONE_SAMPLES> m_bones;
    std::vector<float> m_floats;
    std::vector<EULER> m_eulers;
    std::vector<SIGNAL_BONE> m_signalBones;
    std::vector<SIGNAL> m_signals;
};

namespace detail {
/// A table of rotation keys in the original's BONE_SAMPLES shape.
struct RotTable {
    std::vector<ROT_KEY> keys;
    std::vector<BONE_SAMPLES> bones;
    int size = 0;
    void resize(int nbones, int n) {
        size = n;
        keys.assign(size_t(nbones) * size_t(n), ROT_KEY{});
        bones.assign(size_t(nbones), BONE_SAMPLES{});
        for (int b = 0; b < nbones; ++b) bones[size_t(b)] = BONE_SAMPLES{keys.data() + size_t(b) * size_t(n), nullptr};
    }
    BONE_SAMPLES* data() { return bones.empty() ? nullptr : bones.data(); }
};
/// The original's table read (getRotation and the readers like it): a
/// binary search over `search` entries, the first or last entry outside,
/// else QuatLerp between the two around `time`; `timeAt(i)` and `rotAt(i)`
/// read entry i of a table `size` long (read in place: no copy). An entry
/// at or past `size` (the search wider than the table) is where the
/// original reads past an array: IE_E_LEGACY_BOUNDS.
template <class TimeAt, class RotAt>
ieResult searchRead(TimeAt timeAt, RotAt rotAt, int search, int size, float time, QUATERNION& out, const char* method) {
    auto past = [&]() {
        return fail(IE_E_LEGACY_BOUNDS, (std::string("CWarping::") + method + ": the original reads past its table").c_str());
    };
    ieInt16 low = -1, high = ieInt16(search), element;
    while ((element = ieInt16((high - low) / 2)) > 0) {
        if (low + element >= size) return past();
        if (timeAt(low + element) < time) low = ieInt16(low + element);
        else high = ieInt16(low + element);
    }
    if (low == -1) {
        if (size < 1) return past();
        out = rotAt(0);
        return IE_S_OK;
    }
    if (high == search) {
        if (search - 1 >= size) return past();
        out = rotAt(search - 1);
        return IE_S_OK;
    }
    if (low + 1 >= size) return past();
    float len = timeAt(low + 1) - timeAt(low);
    float f = len > 0 ? (time - timeAt(low)) / len : 0.0f;
    out = quatLerp(rotAt(low), rotAt(low + 1), f);
    return IE_S_OK;
}
}  // namespace detail

/// The original's CWarping: init with a walk and a pose, then read the
/// sampled walk, its filters, the warp and the blended warp at any time.
class CWarping {
public:
    CWarping() = default;
    /// `mode`: PW_MODE_LEGACY (the default: the original's numbers) or PW_MODE_CLEAN.
    explicit CWarping(pw_mode mode) : m_mode(mode) {}
    ~CWarping() = default;
    CWarping(const CWarping&) = delete;
    CWarping& operator=(const CWarping&) = delete;

    float m_WarpStartTime = 2.0f;
    float m_WarpEndTime = 6.0f;

    CMorphData m_Result;
    CMorphData m_Source;
    CMorphData m_BlendedAnim;
    /// Unused by the original's code; left empty here too.
    CMorphData m_BlendedWarp;

    /// The arithmetic of the next init (legacy by default).
    void setMode(pw_mode mode) { m_mode = mode; }
    pw_mode getMode() const { return m_mode; }

    /// Builds the warp of `source_anim` about `target_anim` (thesis 7.4):
    /// samples 2.0 .. 6.0 s at 15 Hz, shifts, then the blended warp of
    /// getBlendedWarp(2.0, 3.5, 4.5, 6.0). Legacy mode smooths the result
    /// once (the original always runs calculateResultLowPass); the clean mode
    /// does not. With m_TimeWarp set, the warp is the 7.3 time warp then
    /// shift (init's commented-out CSederberg put back).
    ieResult init(CEntityComponentRef<Models::IAnimation>& source_anim,
                  CEntityComponentRef<Models::IAnimation>& target_anim) {
        detail::Method method_("CWarping::init");
        shutdown();
        if (!source_anim.get() || !target_anim.get())
            return detail::fail(IE_E_POINTER, "CWarping::init: NULL animation");
        // the keys as they are now (an engine may have re-keyed the animation)
        source_anim->refreshClip();
        target_anim->refreshClip();
        const pw_clip* walk = source_anim->clip();
        if (!walk) return detail::noClip("CWarping::init: the source animation");
        const pw_clip* pose = target_anim->clip();
        if (!pose) return detail::noClip("CWarping::init: the target animation");
        m_poseOwner = target_anim->clipOwner();
        m_WarpStartTime = 2.0f;
        m_WarpEndTime = 6.0f;
        m_WarpPeriodLength = 4.0f;
        m_warpWeight = 0.0f;
        ieResult r = build(walk, pose, pw_schedule{2.0f, 3.5f, 4.5f, 6.0f});
        // legacy: the blended table as init's getBlendedWarp bakes it, on init's arrays
        if (Succeeded(r) && m_mode == PW_MODE_LEGACY) r = bakeBlended(2.0f, 3.5f, 4.5f, 6.0f, *source_anim);
        if (Failed(r)) shutdown();
        return r;
    }

    /// Frees everything; reads fail with IE_E_NOTINIT until the next init.
    void shutdown() {
        m_warp = posewarp::Warping();
        m_morphed = posewarp::Warping();
        m_passBand = posewarp::Warping();
        m_Result.shutdown();
        m_Source.shutdown();
        m_BlendedAnim.shutdown();
        m_BlendedWarp.shutdown();
        m_pose = nullptr;
        m_poseOwner.reset();
        m_one.resize(0, 0);
        m_display.resize(0, 0);
        m_blended.resize(0, 0);
        m_lowPass.clear();
        m_lowPassBones.clear();
        m_lowPassQuats.clear();
        m_lowPassTimes.clear();
        m_lowPassLevels = -1;
        m_eDisplayBones.clear();
        m_eDisplayEulers.clear();
        m_eDisplayTimes.clear();
        m_eDisplaySamples = 0;
        m_pEDisplayArray = nullptr;
        m_pQ1PassDisplayArray = m_pQDisplayArray = m_pQBlendedWarpDisplayArray = nullptr;
        m_pQLowPassArray = nullptr;
        m_BlendedWarpSize = 0;
        m_NumSamples = 0;
    }

    /// The original's setTime: `time`, looped into the animation when past its end.
    ieResult setTime(float time, CEntityComponentRef<Models::IAnimation>& Animation) {
        detail::Method method_("CWarping::setTime");
        if (!Animation.get()) return detail::fail(IE_E_POINTER, "CWarping::setTime: NULL animation");
        if (!std::isfinite(time)) return detail::fail(IE_E_INVALIDARG, "CWarping::setTime: time is not finite");
        m_Time = detail::loopTime(time, Animation->getLength());
        return IE_S_OK;
    }
    float getTime() { return m_Time; }

    /// Quaternion to Euler: the original's formula (legacy) or posewarp's (clean).
    ieResult convertToEuler(const QUATERNION& q, EULER& result) {
        detail::Method method_("CWarping::convertToEuler");
        if (m_mode == PW_MODE_LEGACY) {
            result = detail::legacyEuler(q);
            return IE_S_OK;
        }
        pw_euler e{};
        pw_status s = pw_euler_from_quat(detail::pw(q), &e);
        if (s != PW_OK) return detail::fail(s);
        result = EULER{e.pitch, e.heading, e.bank};
        return IE_S_OK;
    }
    /// Euler to quaternion: the original's formula (legacy) or posewarp's (clean).
    ieResult convertToQuaternion(const EULER& e, QUATERNION& result) {
        detail::Method method_("CWarping::convertToQuaternion");
        if (m_mode == PW_MODE_LEGACY) {
            float cy = std::cos(e.y / 2), sy = std::sin(e.y / 2), cx = std::cos(e.x / 2), sx = std::sin(e.x / 2);
            float cz = std::cos(e.z / 2), sz = std::sin(e.z / 2);
            result.w = (cy * cx * cz) + (sy * sx * sz);
            result.x = (cy * sx * cz) + (sy * cx * sz);
            result.y = (sy * cx * cz) - (cy * sx * sz);
            result.z = (cy * cx * sz) - (sy * sx * cz);
            return IE_S_OK;
        }
        pw_quat q{};
        pw_status s = pw_quat_from_euler(pw_euler{e.x, e.y, e.z}, &q);
        if (s != PW_OK) return detail::fail(s);
        result = detail::ie(q);
        return IE_S_OK;
    }

    /// The sampled walk (`m_Source`'s samples) at `time`, clamped to the window.
    ieResult getRotation(ieUInt16 index, QUATERNION* pRot, float time) {
        detail::Method method_("CWarping::getRotation");
        if (m_mode != PW_MODE_LEGACY || !m_Source.m_pBoneSampleArray)
            return read(m_warp, PW_SOURCE_SAMPLED, index, pRot, time);
        // legacy: m_Source's samples as they stand, as the original reads them
        if (!m_warp) return notInit();
        int n = m_Source.m_noSamples;
        return readKeys(m_Source.m_pBoneSampleArray, size_t(m_Source.m_noBoneTracks), n, n, index, pRot, time,
                        "getRotation");
    }
    /// Low pass `lowPassIndex` at `time`: from m_pQLowPassArray as the
    /// original reads it (fillQSignalArray's table, searched over
    /// m_Source.m_noSamples entries, then QuatLerp), or, after an init
    /// without fillQSignalArray (where the original's array is NULL), the
    /// library's low pass of the sampled walk.
    ieResult getLowPassRotation(ieUInt16 boneIndex, QUATERNION& Rot, ieUInt16 lowPassIndex, float time) {
        detail::Method method_("CWarping::getLowPassRotation");
        if (m_lowPassLevels >= 0) {
            if (lowPassIndex >= m_lowPassLevels || boneIndex >= m_lowPassBonesCount)
                return detail::fail(IE_E_BOUNDS, "CWarping::getLowPassRotation: band or bone out of range");
            if (!std::isfinite(time)) return detail::fail(IE_E_INVALIDARG, "CWarping::getLowPassRotation: time is not finite");
            const QSIGNAL_BONE& sb = m_pQLowPassArray[lowPassIndex].SignalBone[boneIndex];
            return detail::searchRead([&](int i) { return sb.time[i]; }, [&](int i) { return sb.pSigQuaternion[i]; },
                                      m_Source.m_noSamples, m_lowPassSamples, time, Rot, "getLowPassRotation");
        }
        if (!m_warp) return notInit();
        pw_quat q{};
        pw_status s = pw_warping_low_pass_rotation(m_warp.get(), boneIndex, lowPassIndex, time, &q);
        if (s != PW_OK) return detail::fail(s);
        Rot = detail::ie(q);
        return IE_S_OK;
    }
    /// The sampled walk's bands summed (legacy: the lowest counted ten times,
    /// as eulerSumPassBands does).
    ieResult getPassBandRotation(ieUInt16 index, QUATERNION* pRot, float time) {
        detail::Method method_("CWarping::getPassBandRotation");
        return read(m_passBand, PW_SOURCE_PASS_BAND, index, pRot, time);
    }
    /// The warped walk (`m_pQ1PassDisplayArray`) at `time`.
    ieResult get1PassRotation(ieUInt16 index, QUATERNION* pRot, float time) {
        detail::Method method_("CWarping::get1PassRotation");
        if (m_mode != PW_MODE_LEGACY || !m_pQ1PassDisplayArray) return read(m_warp, PW_SOURCE_WARPED, index, pRot, time);
        // legacy: the table as the original reads it (calculateResultLowPass's)
        return readTable(m_one, m_Result.m_noSamples, index, pRot, time, "get1PassRotation");
    }
    /// The sampled walk's position at `time` (the original reads an array
    /// init never fills; here the walk's position at the sample times).
    ieResult getPosition(ieUInt16 index, VECTOR* pPos, float time) {
        detail::Method method_("CWarping::getPosition");
        if (!m_warp) return notInit();
        if (!pPos) return detail::fail(IE_E_POINTER, "CWarping::getPosition: pPos is NULL");
        pw_vec3 p{};
        pw_status s = pw_warping_position(m_warp.get(), PW_SOURCE_SAMPLED, index, time, &p);
        if (s != PW_OK) return detail::fail(s);
        *pPos = detail::ie(p);
        return IE_S_OK;
    }
    /// The unsmoothed warp (`m_pQDisplayArray`): the 7.3 time warp then
    /// shift with m_TimeWarp set, the 7.4 shift without. Legacy: the table
    /// as the original reads it (searched over m_Result.m_noSamples, then
    /// QuatLerp), whatever last wrote it (init, the fill methods, or
    /// calculateLowPass's band sum, as in the original).
    ieResult getMorphedRotation(ieUInt16 index, QUATERNION* pRot, float time) {
        detail::Method method_("CWarping::getMorphedRotation");
        if (m_mode != PW_MODE_LEGACY || !m_pQDisplayArray) return read(m_morphed, PW_SOURCE_WARPED, index, pRot, time);
        return readTable(m_display, m_Result.m_noSamples, index, pRot, time, "getMorphedRotation");
    }

    /// Samples `Animation` over the window into `data` (its rotations, positions and signal).
    ieResult SampleAnimation(CMorphData& data, CEntityComponentRef<Models::IAnimation>& Animation) {
        detail::Method method_("CWarping::SampleAnimation");
        if (!Animation.get()) return detail::fail(IE_E_POINTER, "CWarping::SampleAnimation: NULL animation");
        Animation->refreshClip();
        const pw_clip* c = Animation->clip();
        if (!c) return detail::noClip("CWarping::SampleAnimation: the animation");
        pw_sample_window w{m_WarpStartTime, m_WarpEndTime, 15.0f};
        // legacy: as the original, into the arrays initA / initB sized (their
        // samples from m_WarpStartTime at 15 Hz, their bones); data not yet
        // sized is sized by the window (the original would sample nothing)
        bool sized = m_mode == PW_MODE_LEGACY && data.m_noSamples > 0 && data.m_noBoneTracks > 0;
        if (sized) {
            if (size_t(data.m_noBoneTracks) != Animation->getNumBones())
                return detail::fail(IE_E_MISMATCH, "CWarping::SampleAnimation: the data is sized for another bone count");
            if (data.m_noSamples < 3)
                return detail::fail(IE_E_INVALIDARG, "CWarping::SampleAnimation: the data holds fewer than 3 samples");
            w.end = m_WarpStartTime + float(data.m_noSamples - 1) / 15.0f;
        }
        pw_morph_data* m = nullptr;
        pw_status s = pw_morph_data_new(c, &w, m_mode, &m);
        if (s != PW_OK) return detail::fail(s);
        size_t got = 0;
        if (sized && (pw_morph_data_sample_count(m, &got) != PW_OK || got != size_t(data.m_noSamples))) {
            pw_morph_data_free(m);
            return detail::fail(IE_E_FAIL, "CWarping::SampleAnimation: the samples do not fit the data's size");
        }
        ieResult r = data.assign(posewarp::MorphData(m), c);
        if (Failed(r) || !sized) return r;
        // and, as the original, each sample read from the animation itself at
        // the sample's time looped by its length (setTime, then getRotation)
        float length = Animation->getLength();
        for (int j = 0; j < data.m_noSamples; ++j) {
            float t = data.m_pBoneSampleArray[0].pRotKeys[j].time;
            Animation->setTime(detail::loopTime(t, length));
            for (int i = 0; i < data.m_noBoneTracks; ++i) {
                if (Failed(r = Animation->getRotation(ieUInt16(i), &data.m_pBoneSampleArray[i].pRotKeys[j].rot))) return r;
                if (Failed(r = Animation->getPosition(ieUInt16(i), &data.m_pBoneSampleArray[i].pPosKeys[j].pos))) return r;
            }
        }
        return IE_S_OK;
    }
    /// Fills `data.m_pSignalArray` (signal and low passes) and its bands.
    /// Legacy: as the original, m_noFrequencyBands levels as it stands (1
    /// after convertAnimToEulers: the signal alone, no low pass) and the
    /// bands from them (eulerBandPass); clean: every level and band.
    ieResult calculateLowPass(CMorphData& data) {
        detail::Method method_("CWarping::calculateLowPass");
        if (m_mode == PW_MODE_LEGACY) {
            ieResult r = data.lowPassFromArrays(data.m_noFrequencyBands);
            return Failed(r) ? r : eulerBandPass(data);
        }
        ieResult r = data.fillLowPasses();
        return Failed(r) ? r : eulerBandPass(data);
    }
    /// Fills `data.m_pBandPassArray` with the bands (legacy: from its
    /// m_pSignalArray levels as they stand, as the original).
    ieResult eulerBandPass(CMorphData& data) {
        detail::Method method_("CWarping::eulerBandPass");
        ieResult r = m_mode == PW_MODE_LEGACY ? data.bandsFromLevels() : data.fillBands();
        return Failed(r) ? r : eulerSumPassBands(data);
    }
    /// Fills `data.m_pBandPassArray[0]` with the Euler signal and sets the
    /// band count to 1 (init does this to m_Source and m_BlendedAnim).
    ieResult convertAnimToEulers(CMorphData& anim) {
        detail::Method method_("CWarping::convertAnimToEulers");
        if (!anim.handle()) return detail::fail(IE_E_NOTINIT, "CWarping::convertAnimToEulers: no samples");
        std::vector<float> v(size_t(anim.m_noSamples)), t(size_t(anim.m_noSamples));
        pw_status s = pw_morph_data_sample_times(anim.handle(), t.data(), t.size(), detail::length());
        for (int b = 0; s == PW_OK && b < anim.m_noBoneTracks; ++b)
            for (uint32_t c = 0; s == PW_OK && c < 3; ++c)
                if ((s = pw_morph_data_signal(anim.handle(), size_t(b), c, v.data(), v.size(), detail::length())) == PW_OK)
                    anim.setBand0(size_t(b), c, v.data(), t.data());
        if (s != PW_OK) return detail::fail(s);
        anim.m_noFrequencyBands = 1;  // as the original's
        return IE_S_OK;
    }
    /// Steps of init. Legacy: as the original, on the arrays as they stand:
    /// m_Result's band pass 0 is m_Source's shifted so each channel's mean
    /// over the samples is m_BlendedAnim's first sample (the sums in
    /// floats, as the original's). Clean: what init computed (IE_S_OK after
    /// init, IE_E_NOTINIT before).
    ieResult WarpAnimPose() {
        detail::Method method_("CWarping::WarpAnimPose");
        if (!m_warp) return notInit();
        if (m_mode != PW_MODE_LEGACY) return IE_S_OK;
        int bones = m_Source.m_noBoneTracks, n = m_Source.m_noSamples;
        if (m_Result.m_noBoneTracks < bones || m_Result.m_noSamples < n || m_BlendedAnim.m_noBoneTracks < bones ||
            m_BlendedAnim.m_noSamples < 1)
            return detail::fail(IE_E_LEGACY_BOUNDS, "CWarping::WarpAnimPose: the arrays are not init's sizes");
        for (int j = 0; j < bones; ++j) {
            const SIGNAL_BONE& src = m_Source.m_pBandPassArray[0].SignalBone[j];
            float ax = 0, ay = 0, az = 0;
            for (int i = 0; i < n; ++i) ax = ax + src.pSigEuler[i].x, ay = ay + src.pSigEuler[i].y, az = az + src.pSigEuler[i].z;
            ax = ax / float(n), ay = ay / float(n), az = az / float(n);
            const EULER& p = m_BlendedAnim.m_pBandPassArray[0].SignalBone[j].pSigEuler[0];
            float sx = p.x - ax, sy = p.y - ay, sz = p.z - az;
            SIGNAL_BONE& out = m_Result.m_pBandPassArray[0].SignalBone[j];
            for (int i = 0; i < n; ++i) {
                out.pSigEuler[i] = EULER{src.pSigEuler[i].x + sx, src.pSigEuler[i].y + sy, src.pSigEuler[i].z + sz};
                out.time[i] = src.time[i];
            }
        }
        return IE_S_OK;
    }
    /// Legacy: as the original, on `data`'s arrays as they stand: band pass
    /// 0 copied to level 0 (and its times to the samples), one level of the
    /// low pass, and m_pQ1PassDisplayArray (what get1PassRotation reads)
    /// from it through convertToQuaternion. Clean: what init computed.
    ieResult calculateResultLowPass(CMorphData& data) {
        detail::Method method_("CWarping::calculateResultLowPass");
        if (!m_warp) return notInit();
        if (m_mode != PW_MODE_LEGACY) return IE_S_OK;
        if (data.bandCount() < 1 || !data.m_pSignalArray || !data.m_pBandPassArray)
            return detail::fail(IE_E_LEGACY_BOUNDS, "CWarping::calculateResultLowPass: the data has no second level");
        int bones = data.m_noBoneTracks, n = data.m_noSamples;
        for (int j = 0; j < bones; ++j)
            for (int i = 0; i < n; ++i) {
                const SIGNAL_BONE& b0 = data.m_pBandPassArray[0].SignalBone[j];
                data.m_pSignalArray[0].SignalBone[j].pSigEuler[i] = b0.pSigEuler[i];
                data.m_pSignalArray[0].SignalBone[j].time[i] = b0.time[i];
                data.m_pBoneSampleArray[j].pRotKeys[i].time = b0.time[i];
            }
        if (Failed(data.lowPassLevel(0))) return IE_E_LEGACY_BOUNDS;
        m_one.resize(bones, n);
        for (int j = 0; j < bones; ++j)
            for (int k = 0; k < n; ++k) {
                const SIGNAL_BONE& l1 = data.m_pSignalArray[1].SignalBone[j];
                QUATERNION q{};
                convertToQuaternion(l1.pSigEuler[k], q);
                m_one.bones[size_t(j)].pRotKeys[k] = ROT_KEY{l1.time[k], q};
            }
        m_pQ1PassDisplayArray = m_one.data();
        return IE_S_OK;
    }
    /// m_pQDisplayArray from m_Result's band pass 0 (convertToQuaternion),
    /// on the arrays as they stand; getMorphedRotation reads it.
    ieResult fillNonFilteredTimeWarpQDisplayArray() {
        detail::Method method_("CWarping::fillNonFilteredTimeWarpQDisplayArray");
        if (!m_warp) return notInit();
        int bones = m_Result.m_noBoneTracks, n = m_Result.m_noSamples;
        m_display.resize(bones, n);
        for (int j = 0; j < bones; ++j)
            for (int k = 0; k < n; ++k) {
                const SIGNAL_BONE& b0 = m_Result.m_pBandPassArray[0].SignalBone[j];
                QUATERNION q{};
                convertToQuaternion(b0.pSigEuler[k], q);
                m_display.bones[size_t(j)].pRotKeys[k] = ROT_KEY{b0.time[k], q};
            }
        m_pQDisplayArray = m_display.data();
        return IE_S_OK;
    }
    /// m_pQLowPassArray from `data`'s low-pass levels (its m_pSignalArray,
    /// m_noFrequencyBands of them) as the original converts them: each
    /// Euler triple to a quaternion (convertToQuaternion), then every one
    /// whose dot with the one before is below 1 negated (nearly all: the
    /// original's test). getLowPassRotation reads it. Works on any CWarping,
    /// initialised or not (a filter helper, as in Example1).
    ieResult fillQSignalArray(CMorphData& data) {
        detail::Method method_("CWarping::fillQSignalArray");
        int levels = data.m_noFrequencyBands, bones = data.m_noBoneTracks, n = data.m_noSamples;
        if (levels < 0 || levels > data.bandCount() || !data.m_pSignalArray)
            return detail::fail(IE_E_LEGACY_BOUNDS, "CWarping::fillQSignalArray: m_noFrequencyBands past the arrays");
        size_t L = size_t(levels), B = size_t(bones), N = size_t(n);
        m_lowPassQuats.assign(L * B * N, QUATERNION{});
        m_lowPassTimes.assign(L * B * N, 0.0f);
        m_lowPassBones.assign(L * B, QSIGNAL_BONE{});
        m_lowPass.assign(L + 1, QSIGNAL{nullptr});
        for (size_t i = 0; i < L; ++i) {
            m_lowPass[i].SignalBone = m_lowPassBones.data() + i * B;
            for (size_t j = 0; j < B; ++j) {
                size_t off = (i * B + j) * N;
                m_lowPassBones[i * B + j] = QSIGNAL_BONE{m_lowPassTimes.data() + off, m_lowPassQuats.data() + off};
                for (size_t k = 0; k < N; ++k) {
                    QUATERNION& q = m_lowPassQuats[off + k];
                    convertToQuaternion(data.m_pSignalArray[i].SignalBone[j].pSigEuler[k], q);
                    m_lowPassTimes[off + k] = data.m_pSignalArray[i].SignalBone[j].time[k];
                }
                for (size_t k = 1; k < N; ++k) {
                    QUATERNION& q = m_lowPassQuats[off + k];
                    const QUATERNION& p = m_lowPassQuats[off + k - 1];
                    if (q.x * p.x + q.y * p.y + q.z * p.z + q.w * p.w < 1) q = QUATERNION{-q.x, -q.y, -q.z, -q.w};
                }
            }
        }
        m_lowPassLevels = levels;
        m_lowPassBonesCount = bones;
        m_lowPassSamples = n;
        m_pQLowPassArray = m_lowPass.data();
        return IE_S_OK;
    }
    /// m_pEDisplayArray: `data`'s band passes summed, as the original: the
    /// lowest (legacy: ten times, the listing's factor) and then each band
    /// above it, timed by band 0; then fillQDisplayArray(data). On the
    /// arrays as they stand (calculateLowPass and eulerBandPass end with it,
    /// as the original's do, so they leave m_pQDisplayArray the band sum).
    ieResult eulerSumPassBands(CMorphData& data) {
        detail::Method method_("CWarping::eulerSumPassBands");
        ieResult r = sumBands(data, m_mode == PW_MODE_LEGACY ? 10.0f : 1.0f, "eulerSumPassBands");
        return Failed(r) ? r : fillQDisplayArray(data);
    }
    /// m_pQDisplayArray from m_pEDisplayArray (convertToQuaternion, signs as
    /// it gives them), `data`'s bones and samples; getMorphedRotation reads it.
    ieResult fillQDisplayArray(CMorphData& data) {
        detail::Method method_("CWarping::fillQDisplayArray");
        return displayFromEulers(data.m_noBoneTracks, data.m_noSamples, "fillQDisplayArray");
    }
    /// m_pEDisplayArray: m_Result's band passes summed (no factor), then
    /// fillMorphedQDisplayArray (the filtered time-warp flow's last steps).
    ieResult eulerSumMorphed() {
        detail::Method method_("CWarping::eulerSumMorphed");
        if (!m_warp) return notInit();
        ieResult r = sumBands(m_Result, 1.0f, "eulerSumMorphed");
        return Failed(r) ? r : fillMorphedQDisplayArray();
    }
    /// m_pQDisplayArray from m_pEDisplayArray, m_Result's bones and samples.
    ieResult fillMorphedQDisplayArray() {
        detail::Method method_("CWarping::fillMorphedQDisplayArray");
        return displayFromEulers(m_Result.m_noBoneTracks, m_Result.m_noSamples, "fillMorphedQDisplayArray");
    }

    /// As the listing's: assigns its by-value argument, so the caller gets
    /// nothing back (read `m_Source.m_pBoneSampleArray`).
    ieResult getBoneSampleArray(BONE_SAMPLES* Result) {
        Result = m_pBoneSampleArray;
        (void)Result;
        return IE_S_OK;
    }
    /// Declared in the listing's header and defined nowhere: IE_E_NOTIMPL.
    ieResult lowPassTimeWarpedSignal() {
        return detail::fail(IE_E_NOTIMPL, "CWarping::lowPassTimeWarpedSignal: the listing never defines it");
    }

    /// Re-times the blended warp: walk until `walk1`, ramp in to `blend1`,
    /// warp until `warp`, ramp out to `blend2` (within 2.0 .. 6.0 s, in order).
    ieResult getBlendedWarp(float walk1, float blend1, float warp, float blend2,
                            CEntityComponentRef<Models::IAnimation>& Animation) {
        detail::Method method_("CWarping::getBlendedWarp");
        if (!m_warp) return notInit();
        if (!Animation.get()) return detail::fail(IE_E_POINTER, "CWarping::getBlendedWarp: NULL animation");
        Animation->refreshClip();
        const pw_clip* walk = Animation->clip();
        if (!walk) return detail::noClip("CWarping::getBlendedWarp: the animation");
        if (m_mode != PW_MODE_LEGACY) return build(walk, m_pose, pw_schedule{walk1, blend1, warp, blend2});
        // as the original: the table baked again on the arrays as they stand
        // (getRotation's samples, get1PassRotation's table) and `Animation`;
        // nothing else changes. Any four finite times, in any order, as the original takes them.
        for (float t : {walk1, blend1, warp, blend2})
            if (!std::isfinite(t)) return detail::fail(IE_E_INVALIDARG, "CWarping::getBlendedWarp: a schedule time is not finite");
        return bakeBlended(walk1, blend1, warp, blend2, *Animation);
    }
    /// The blended warp at `time`. Legacy: the table as the original reads
    /// it (its search over m_Source.m_noSamples entries, the entry 0 it reads
    /// at either end, then QuatLerp of the two around `time`, extrapolating
    /// past the last it searched), IE_E_LEGACY_BOUNDS where that reads
    /// outside the table.
    ieResult getBlendedWarpRotation(ieUInt16 boneIndex, QUATERNION& Rot, float time) {
        detail::Method method_("CWarping::getBlendedWarpRotation");
        if (m_mode != PW_MODE_LEGACY) return read(m_warp, PW_SOURCE_BLENDED, boneIndex, &Rot, time);
        if (!m_warp) return notInit();
        if (boneIndex >= m_blended.bones.size())
            return detail::fail(IE_E_BOUNDS, "CWarping::getBlendedWarpRotation: bone out of range");
        if (!std::isfinite(time)) return detail::fail(IE_E_INVALIDARG, "CWarping::getBlendedWarpRotation: time is not finite");
        const ROT_KEY* keys = m_blended.bones[boneIndex].pRotKeys;
        const int size = m_blended.size, search = m_Source.m_noSamples;
        bool outside = false;
        auto K = [&](int i) -> const ROT_KEY& {
            if (i < 0 || i >= size) {
                outside = true;
                i = 0;
            }
            return keys[i];
        };
        if (size < 1)
            return detail::fail(IE_E_LEGACY_BOUNDS, "CWarping::getBlendedWarpRotation: the original reads an empty table");
        ieInt16 low = -1, high = ieInt16(search), element;
        while (!outside && (element = ieInt16((high - low) / 2)) > 0) {
            if (K(low + element).time < time) low = ieInt16(low + element);
            else high = ieInt16(low + element);
        }
        const ROT_KEY &a = K(low), &b = K(low + 1);
        if (outside)
            return detail::fail(IE_E_LEGACY_BOUNDS,
                                "CWarping::getBlendedWarpRotation: the original reads past its table here");
        float len = b.time - a.time;
        float f = len > 0 ? (time - a.time) / len : 0.0f;
        Rot = detail::quatLerp(a.rot, b.rot, f);
        return IE_S_OK;
    }

    /// The posewarp handle behind this object (NULL before init), for calls
    /// the original has no name for.
    const pw_warping* handle() const { return m_warp.get(); }

    float m_Time = 0.0f;
    float m_WarpPeriodLength = 4.0f;
    float m_warpWeight = 0.0f;
    /// The number of samples (the original declares it and never sets it).
    ieInt16 m_NumSamples = 0;
    /// Never set by the original's init; NULL here.
    BONE_SAMPLES* m_pBoneSampleArray = nullptr;
    SIGNAL* m_pSignalArray = nullptr;
    VECTOR* m_pRootPositions = nullptr;
    SIGNAL_BONE* m_pEDisplayArray = nullptr;
    /// The low passes of the sampled walk as quaternions (fillQSignalArray's flips in legacy mode).
    QSIGNAL* m_pQLowPassArray = nullptr;
    /// The unsmoothed warp at the samples (what getMorphedRotation reads).
    BONE_SAMPLES* m_pQDisplayArray = nullptr;
    /// The blended warp's table (legacy: baked at 15 Hz from 0; clean: the same times, evaluated).
    BONE_SAMPLES* m_pQBlendedWarpDisplayArray = nullptr;
    /// The warp at the samples (what get1PassRotation reads).
    BONE_SAMPLES* m_pQ1PassDisplayArray = nullptr;
    /// Entries per bone of m_pQBlendedWarpDisplayArray.
    int m_BlendedWarpSize = 0;
    /// Set before init: the 7.3 time warp then shift (init's commented-out
    /// CSederberg put back, the transcription's switch) instead of the 7.4
    /// shift, for every read of the warp.
    bool m_TimeWarp = false;

private:
    /// m_pEDisplayArray: `data`'s bands summed from the lowest (times
    /// `lowest`) up, timed by band 0, as the original's loops.
    ieResult sumBands(CMorphData& data, float lowest, const char* method) {
        int bands = data.m_noFrequencyBands, bones = data.m_noBoneTracks, n = data.m_noSamples;
        if (bands < 1 || bands > std::max(1, data.bandCount()) || !data.m_pBandPassArray)
            return detail::fail(IE_E_LEGACY_BOUNDS,
                                (std::string("CWarping::") + method + ": m_noFrequencyBands is outside the arrays' bands").c_str());
        m_eDisplayEulers.assign(size_t(bones) * size_t(n), EULER{});
        m_eDisplayTimes.assign(size_t(bones) * size_t(n), 0.0f);
        m_eDisplayBones.assign(size_t(bones), SIGNAL_BONE{});
        for (int j = 0; j < bones; ++j) {
            size_t off = size_t(j) * size_t(n);
            m_eDisplayBones[size_t(j)] = SIGNAL_BONE{m_eDisplayTimes.data() + off, m_eDisplayEulers.data() + off};
            for (int k = 0; k < n; ++k) {
                EULER& e = m_eDisplayEulers[off + size_t(k)];
                for (int i = 0; i < bands; ++i) {
                    const EULER& b = data.m_pBandPassArray[bands - 1 - i].SignalBone[j].pSigEuler[k];
                    if (i == 0) {
                        e = lowest == 1.0f ? b : EULER{b.x * lowest, b.y * lowest, b.z * lowest};
                        m_eDisplayTimes[off + size_t(k)] = data.m_pBandPassArray[0].SignalBone[j].time[k];
                    } else {
                        e = EULER{e.x + b.x, e.y + b.y, e.z + b.z};
                    }
                }
            }
        }
        m_pEDisplayArray = m_eDisplayBones.empty() ? nullptr : m_eDisplayBones.data();
        m_eDisplaySamples = n;
        return IE_S_OK;
    }
    /// m_pQDisplayArray from m_pEDisplayArray: `bones` x `n` entries.
    ieResult displayFromEulers(int bones, int n, const char* method) {
        if (!m_pEDisplayArray || size_t(bones) > m_eDisplayBones.size() || n > m_eDisplaySamples)
            return detail::fail(IE_E_NOTINIT,
                                (std::string("CWarping::") + method + ": m_pEDisplayArray is not filled for these sizes").c_str());
        m_display.resize(bones, n);
        for (int j = 0; j < bones; ++j)
            for (int k = 0; k < n; ++k) {
                QUATERNION q{};
                convertToQuaternion(m_pEDisplayArray[j].pSigEuler[k], q);
                m_display.bones[size_t(j)].pRotKeys[k] = ROT_KEY{m_pEDisplayArray[j].time[k], q};
            }
        m_pQDisplayArray = m_display.data();
        return IE_S_OK;
    }

    /// The original's getBlendedWarp loop: at 0, 1/15, ... while below the
    /// animation's length, the sampled walk (getRotation) before `walk1`,
    /// the animation's own rotation and the warp (get1PassRotation) blended
    /// by QuatLerp on the ramps, the warp between them, the animation after
    /// `blend2`, into m_pQBlendedWarpDisplayArray. A table longer than the
    /// original's array ((int)(length * 15) + 1 entries) is IE_E_LEGACY_BOUNDS.
    ieResult bakeBlended(float walk1, float blend1, float warp, float blend2, Models::IAnimation& anim) {
        float length = anim.getLength();
        int bones = m_Result.m_noBoneTracks;
        float step = 1.0f / float(m_Result.m_samplingRate > 0 ? m_Result.m_samplingRate : 15);
        std::vector<float> times;
        for (float t = 0.0f; t < length && times.size() < size_t(PW_MAX_SAMPLES); t = t + step) times.push_back(t);
        if (!(length >= 0.0f) || times.size() > size_t(length * float(m_Result.m_samplingRate)) + 1)
            return detail::fail(IE_E_LEGACY_BOUNDS, "CWarping::getBlendedWarp: the original writes past its table");
        detail::RotTable table;
        table.resize(bones, int(times.size()));
        for (int i = 0; i < bones; ++i)
            for (size_t j = 0; j < times.size(); ++j) {
                float t = times[j];
                QUATERNION q{}, walk{}, warped{};
                ieResult r = IE_S_OK;
                auto both = [&]() {
                    anim.setTime(t);
                    r = anim.getRotation(ieUInt16(i), &walk);
                    if (Succeeded(r)) r = get1PassRotation(ieUInt16(i), &warped, t);
                };
                if (t < walk1) {
                    r = getRotation(ieUInt16(i), &q, t);
                } else if (t < blend1) {
                    both();
                    q = detail::quatLerp(walk, warped, (t - walk1) / (blend1 - walk1));
                } else if (t < warp) {
                    r = get1PassRotation(ieUInt16(i), &q, t);
                } else if (t < blend2) {
                    both();
                    q = detail::quatLerp(walk, warped, 1.0f - (t - warp) / (blend2 - warp));
                } else {
                    anim.setTime(t);
                    r = anim.getRotation(ieUInt16(i), &q);
                }
                if (Failed(r)) return r;
                table.bones[size_t(i)].pRotKeys[j] = ROT_KEY{t, q};
            }
        m_blended = std::move(table);
        m_pQBlendedWarpDisplayArray = m_blended.data();
        m_BlendedWarpSize = m_blended.size;
        return IE_S_OK;
    }

    /// One of the kit's rotation tables read as the original reads its
    /// tables: `search` entries searched, then QuatLerp.
    ieResult readTable(const detail::RotTable& t, int search, ieUInt16 index, QUATERNION* pRot, float time,
                       const char* method) const {
        return readKeys(t.bones.empty() ? nullptr : t.bones.data(), t.bones.size(), t.size, search, index, pRot, time,
                        method);
    }
    /// Bone `index` of a table of `bones` bones, `size` keys each, read in
    /// place as the original reads its tables.
    ieResult readKeys(const BONE_SAMPLES* table, size_t bones, int size, int search, ieUInt16 index, QUATERNION* pRot,
                      float time, const char* method) const {
        std::string m = std::string("CWarping::") + method;
        if (!pRot) return detail::fail(IE_E_POINTER, (m + ": the out-pointer is NULL").c_str());
        if (index >= bones) return detail::fail(IE_E_BOUNDS, (m + ": bone out of range").c_str());
        if (!std::isfinite(time)) return detail::fail(IE_E_INVALIDARG, (m + ": time is not finite").c_str());
        const ROT_KEY* keys = table[index].pRotKeys;
        return detail::searchRead([keys](int i) { return keys[i].time; }, [keys](int i) { return keys[i].rot; }, search,
                                  size, time, *pRot, method);
    }

    ieResult notInit() const { return detail::fail(IE_E_NOTINIT, "CWarping: not initialised (init first)"); }
    ieResult initDone() const { return m_warp ? IE_S_OK : notInit(); }
    ieResult read(const posewarp::Warping& w, pw_source source, ieUInt16 bone, QUATERNION* out, float time) const {
        if (!w) return notInit();
        if (!out) return detail::fail(IE_E_POINTER, "CWarping: rotation out-pointer is NULL");
        pw_quat q{};
        pw_status s = pw_warping_rotation(w.get(), source, bone, time, &q);
        if (s != PW_OK) return detail::fail(s);
        *out = detail::ie(q);
        return IE_S_OK;
    }
    static ieResult make(const pw_clip* walk, const pw_clip* pose, const pw_warp_config& c, pw_mode mode,
                         posewarp::Warping& out) {
        pw_warping* w = nullptr;
        pw_status s = pw_warping_new(walk, pose, &c, mode, &w);
        if (s != PW_OK) return detail::fail(s);
        out = posewarp::Warping(w);
        return IE_S_OK;
    }

    ieResult build(const pw_clip* walk, const pw_clip* pose, pw_schedule schedule) {
        pw_warp_config c = pw_warp_config_default();
        c.schedule = schedule;
        c.smoothing = m_mode == PW_MODE_LEGACY ? 1 : 0;
        c.method = m_TimeWarp ? PW_METHOD_TIMEWARP_SHIFT : PW_METHOD_SHIFT;
        posewarp::Warping warp, morphed, passBand;
        ieResult r = make(walk, pose, c, m_mode, warp);
        if (Failed(r)) return r;
        pw_warp_config m = c;
        m.smoothing = 0;
        if (Failed(r = make(walk, pose, m, m_mode, morphed))) return r;
        size_t bands = 0;
        pw_status s = pw_warping_band_count(warp.get(), &bands);
        if (s != PW_OK) return detail::fail(s);
        std::vector<float> gains(bands, 1.0f);
        if (m_mode == PW_MODE_LEGACY && bands > 0) gains.back() = 10.0f;  // eulerSumPassBands' factor
        pw_warping* g = nullptr;
        if ((s = pw_warping_with_band_gains(warp.get(), gains.data(), gains.size(), &g)) != PW_OK)
            return detail::fail(s);
        passBand = posewarp::Warping(g);

        pw_morph_data *src = nullptr, *res = nullptr, *smooth = nullptr, *pz = nullptr;
        if ((s = pw_warping_morph_data(warp.get(), PW_MORPH_SOURCE, &src)) != PW_OK) return detail::fail(s);
        posewarp::MorphData source(src);
        // m_Result's band pass 0 is the shifted (or time-warped) signal before
        // calculateResultLowPass; the smoothed one is its m_pSignalArray[1]
        if ((s = pw_warping_morph_data(morphed.get(), PW_MORPH_RESULT, &res)) != PW_OK) return detail::fail(s);
        posewarp::MorphData result(res);
        if ((s = pw_warping_morph_data(warp.get(), PW_MORPH_RESULT, &smooth)) != PW_OK) return detail::fail(s);
        posewarp::MorphData smoothed(smooth);
        if ((s = pw_morph_data_new(pose, &c.window, m_mode, &pz)) != PW_OK) return detail::fail(s);
        posewarp::MorphData poseData(pz);
        if (Failed(r = m_Source.assign(std::move(source), walk))) return r;
        if (Failed(r = m_Result.assign(std::move(result), walk))) return r;
        if (m_mode == PW_MODE_LEGACY && Failed(r = m_Result.asResultOfInit(smoothed.get()))) return r;
        if (Failed(r = m_BlendedAnim.assign(std::move(poseData), pose))) return r;
        m_warp = std::move(warp);
        m_morphed = std::move(morphed);
        m_passBand = std::move(passBand);
        m_pose = pose;
        m_NumSamples = static_cast<ieInt16>(m_Source.m_noSamples);
        r = fillTables(walk);
        m_Source.m_noFrequencyBands = m_BlendedAnim.m_noFrequencyBands = 1;  // convertAnimToEulers' doing
        return r;
    }

    ieResult fillTables(const pw_clip* walk) {
        int bones = m_Source.m_noBoneTracks, n = m_Source.m_noSamples;
        m_one.resize(bones, n);
        m_display.resize(bones, n);
        for (int b = 0; b < bones; ++b)
            for (int k = 0; k < n; ++k) {
                float t = m_Source.m_pBoneSampleArray[b].pRotKeys[k].time;
                QUATERNION q{}, d{};
                if (m_mode == PW_MODE_LEGACY && m_Result.bandCount() > 0) {
                    // as calculateResultLowPass and fillNonFilteredTimeWarpQDisplayArray
                    // write them: m_Result's low pass and band pass 0 through
                    // convertToQuaternion, signs as that formula gives them
                    const SIGNAL_BONE &one = m_Result.m_pSignalArray[1].SignalBone[b],
                                      &shifted = m_Result.m_pBandPassArray[0].SignalBone[b];
                    convertToQuaternion(one.pSigEuler[k], q);
                    convertToQuaternion(shifted.pSigEuler[k], d);
                    m_one.bones[size_t(b)].pRotKeys[k] = ROT_KEY{one.time[k], q};
                    m_display.bones[size_t(b)].pRotKeys[k] = ROT_KEY{shifted.time[k], d};
                    continue;
                }
                ieResult r = get1PassRotation(ieUInt16(b), &q, t);
                if (Succeeded(r)) r = getMorphedRotation(ieUInt16(b), &d, t);
                if (Failed(r)) return r;
                m_one.bones[size_t(b)].pRotKeys[k] = ROT_KEY{t, q};
                m_display.bones[size_t(b)].pRotKeys[k] = ROT_KEY{t, d};
            }
        ieResult r = fillBlendedTable(walk);
        if (Failed(r)) return r;
        // low passes as quaternions, at the samples
        size_t bands = size_t(m_Source.bandCount());
        m_lowPassQuats.assign(bands * size_t(bones) * size_t(n), QUATERNION{});
        m_lowPassTimes.assign(bands * size_t(bones) * size_t(n), 0.0f);
        m_lowPassBones.assign(bands * size_t(bones), QSIGNAL_BONE{});
        m_lowPass.assign(bands + 1, QSIGNAL{nullptr});
        for (size_t k = 0; k < bands; ++k) {
            m_lowPass[k].SignalBone = m_lowPassBones.data() + k * size_t(bones);
            for (int b = 0; b < bones; ++b) {
                size_t off = (k * size_t(bones) + size_t(b)) * size_t(n);
                m_lowPassBones[k * size_t(bones) + size_t(b)] =
                    QSIGNAL_BONE{m_lowPassTimes.data() + off, m_lowPassQuats.data() + off};
                for (int i = 0; i < n; ++i) {
                    float t = m_Source.m_pBoneSampleArray[b].pRotKeys[i].time;
                    QUATERNION q{};
                    ieResult r = getLowPassRotation(ieUInt16(b), q, ieUInt16(k), t);
                    if (Failed(r)) return r;
                    m_lowPassTimes[off + size_t(i)] = t;
                    m_lowPassQuats[off + size_t(i)] = q;
                }
            }
        }
        m_pQ1PassDisplayArray = m_one.data();
        m_pQDisplayArray = m_display.data();
        m_pQLowPassArray = bands ? m_lowPass.data() : nullptr;
        return IE_S_OK;
    }

    /// Clean mode: m_pQBlendedWarpDisplayArray as the blended warp evaluated
    /// at the original's times (0, 1/15, ... while below the walk's length).
    /// (Legacy: init and getBlendedWarp bake the original's table, bakeBlended.)
    ieResult fillBlendedTable(const pw_clip* walk) {
        if (m_mode == PW_MODE_LEGACY) return IE_S_OK;
        int bones = m_Source.m_noBoneTracks;
        pw_status s = PW_OK;
        {
            float length = 0.0f;
            if ((s = pw_clip_duration(walk, &length)) != PW_OK) return detail::fail(s);
            std::vector<float> times;
            for (float t = 0.0f; t < length && times.size() < size_t(PW_MAX_SAMPLES); t = t + 1.0f / 15.0f)
                times.push_back(t);
            m_blended.resize(bones, int(times.size()));
            for (int b = 0; b < bones; ++b)
                for (size_t k = 0; k < times.size(); ++k) {
                    QUATERNION q{};
                    ieResult r = getBlendedWarpRotation(ieUInt16(b), q, times[k]);
                    if (Failed(r)) return r;
                    m_blended.bones[size_t(b)].pRotKeys[k] = ROT_KEY{times[k], q};
                }
        }
        m_pQBlendedWarpDisplayArray = m_blended.data();
        m_BlendedWarpSize = m_blended.size;
        return IE_S_OK;
    }

    pw_mode m_mode = PW_MODE_LEGACY;
    posewarp::Warping m_warp, m_morphed, m_passBand;
    /// The pose init read (getBlendedWarp's clean rebuild reads it again),
    /// and its owner when the kit built it from an engine's keys.
    const pw_clip* m_pose = nullptr;
    std::shared_ptr<const posewarp::Clip> m_poseOwner;
    detail::RotTable m_one, m_display, m_blended;
    std::vector<SIGNAL_BONE> m_eDisplayBones;
    std::vector<EULER> m_eDisplayEulers;
    std::vector<float> m_eDisplayTimes;
    int m_eDisplaySamples = 0;
    std::vector<QSIGNAL> m_lowPass;
    /// Levels, bones and samples of a table fillQSignalArray made (-1: none).
    int m_lowPassLevels = -1, m_lowPassBonesCount = 0, m_lowPassSamples = 0;
    std::vector<QSIGNAL_BONE> m_lowPassBones;
    std::vector<QUATERNION> m_lowPassQuats;
    std::vector<float> m_lowPassTimes;
};

}  // namespace IE

/// The original's 2-D point (x time, y value), outside IE as in common.h.
struct MYPOINT {
    float x;
    float y;
};

namespace IE {

/// The original's CSederberg: time warps `a` (down the grid's side, the
/// target) against `b` (the source) per band, Euler channel and bone
/// (thesis 6.5, 6.6) and writes the warped signals into `result`'s band
/// passes, timed by `a` (timeReassignment). Legacy mode (the default, as
/// the original's) reads the arrays as they stand, every one of `a`'s
/// m_noFrequencyBands bands (1 after convertAnimToEulers, 5 after
/// calculateLowPass on 4 s); the clean mode warps the libraries' signals
/// into band 0. The constructor cannot return a code: read getResult().
class CSederberg {
public:
    CSederberg(CMorphData& a, CMorphData& b, CMorphData& result, float morphStartTime, float morphEndTime,
               pw_mode mode = PW_MODE_LEGACY)
        : m_WarpStartTime(morphStartTime), m_WarpEndTime(morphEndTime) {
        detail::Method method_("CSederberg::CSederberg");
        m_NoAcrossPoints = b.m_noSamples;
        m_NoDownPoints = a.m_noSamples;
        m_status = run(a, b, result, mode);
    }
    ~CSederberg() = default;

    /// IE_S_OK when the constructor's warp ran, else why not (ieLastError()).
    ieResult getResult() const { return m_status; }

    float maximum(float a, float b) { return a > b ? a : b; }
    float minimum(float a, float b) { return a < b ? a : b; }
    float crossProduct(MYPOINT a, MYPOINT b) { return (a.x * b.y) - (b.x * a.y); }
    float dotProduct(MYPOINT a, MYPOINT b) { return (a.x * b.x) + (a.y * b.y); }
    MYPOINT average(std::vector<MYPOINT>& value) {
        float sx = 0.0f, sy = 0.0f;
        for (const MYPOINT& p : value) {
            sx += p.x;
            sy += p.y;
        }
        float n = static_cast<float>(value.size());
        return MYPOINT{sx / n, sy / n};
    }

    int m_NoAcrossPoints = 0;
    int m_NoDownPoints = 0;
    float m_WarpStartTime = 0.0f;
    float m_WarpEndTime = 0.0f;
    /// Emptied at the end of each grid by the original's findOptimalPath; empty here too.
    std::vector<MYPOINT> m_vOptimalPath;
    /// The last grid's result (the last band's z channel of the last bone):
    /// legacy, the original's m_vPathResult, the path's (time, value)
    /// points; clean, `a`'s sample times and the warped values.
    std::vector<MYPOINT> m_vPathResult;
    /// The library's handle, clean mode only (NULL in legacy mode, which
    /// warps the arrays one grid at a time, and when the constructor failed).
    const pw_timewarp* handle() const { return m_warp.get(); }

private:
    /// Legacy: the original's loops on the arrays as they stand: for each of
    /// `a`'s m_noFrequencyBands bands, each channel and bone, one grid of
    /// `a`'s band (down) against `b`'s (across), its first m_noSamples points
    /// into `result`'s band; then `a`'s times (timeReassignment).
    ieResult runArrays(CMorphData& a, CMorphData& b, CMorphData& result) {
        int bands = a.m_noFrequencyBands, bones = a.m_noBoneTracks, na = a.m_noSamples, nb = b.m_noSamples;
        if (!a.m_pBandPassArray || !b.m_pBandPassArray || bands < 1 || bands > a.bandCount() || bands > b.bandCount())
            return detail::fail(IE_E_NOTINIT, "CSederberg: a and b need band passes (SampleAnimation and convertAnimToEulers, or calculateLowPass)");
        if (b.m_noBoneTracks < bones || result.m_noBoneTracks < bones || result.m_noSamples < na ||
            result.bandCount() < bands)
            return detail::fail(IE_E_MISMATCH, "CSederberg: b and result must hold a's bones, samples and bands (initB or SampleAnimation)");
        std::vector<pw_point> down(static_cast<size_t>(na)), across(static_cast<size_t>(nb)),
            out(static_cast<size_t>(na + nb) * 2);
        std::vector<MYPOINT> last;
        for (int i = 0; i < bands; ++i)
            for (int c = 0; c < 3; ++c)
                for (int j = 0; j < bones; ++j) {
                    auto value = [c](const EULER& e) { return c == 0 ? e.x : c == 1 ? e.y : e.z; };
                    const SIGNAL_BONE &sa = a.m_pBandPassArray[i].SignalBone[j], &sb = b.m_pBandPassArray[i].SignalBone[j];
                    for (int k = 0; k < na; ++k) down[size_t(k)] = pw_point{sa.time[k], value(sa.pSigEuler[k])};
                    for (int k = 0; k < nb; ++k) across[size_t(k)] = pw_point{sb.time[k], value(sb.pSigEuler[k])};
                    size_t got = 0;
                    pw_status s = pw_legacy_sederberg_grid(down.data(), down.size(), across.data(), across.size(), nullptr,
                                                           out.data(), out.size(), &got);
                    if (s != PW_OK) return detail::fail(s);
                    if (got < size_t(na))
                        return detail::fail(IE_E_LEGACY_BOUNDS, "CSederberg: the original reads m_vPathResult past its end");
                    SIGNAL_BONE& r = result.m_pBandPassArray[i].SignalBone[j];
                    for (int m = 0; m < na; ++m) {
                        r.time[m] = out[size_t(m)].x;
                        EULER& e = r.pSigEuler[m];
                        (c == 0 ? e.x : c == 1 ? e.y : e.z) = out[size_t(m)].y;
                    }
                    last.resize(got);
                    for (size_t m = 0; m < got; ++m) last[m] = MYPOINT{out[m].x, out[m].y};
                }
        for (int i = 0; i < bands; ++i)
            for (int j = 0; j < bones; ++j)
                for (int k = 0; k < na; ++k)
                    result.m_pBandPassArray[i].SignalBone[j].time[k] = a.m_pBandPassArray[i].SignalBone[j].time[k];
        m_vPathResult = std::move(last);
        return IE_S_OK;
    }

    ieResult run(CMorphData& a, CMorphData& b, CMorphData& result, pw_mode mode) {
        if (mode == PW_MODE_LEGACY) return runArrays(a, b, result);
        if (!a.handle() || !b.handle())
            return detail::fail(IE_E_NOTINIT, "CSederberg: a and b need samples (SampleAnimation or a CWarping's)");
        if (result.m_noBoneTracks != a.m_noBoneTracks || result.m_noSamples != a.m_noSamples)
            return detail::fail(IE_E_MISMATCH, "CSederberg: result is not sized like a (initB or SampleAnimation)");
        pw_timewarp* t = nullptr;
        pw_status s = pw_timewarp_new(a.handle(), b.handle(), nullptr, mode, &t);
        if (s != PW_OK) return detail::fail(s);
        m_warp = posewarp::TimeWarp(t);
        size_t n = size_t(a.m_noSamples);
        std::vector<float> v(n), times(n);
        if ((s = pw_morph_data_sample_times(a.handle(), times.data(), n, detail::length())) != PW_OK) return detail::fail(s);
        for (int bone = 0; bone < a.m_noBoneTracks; ++bone)
            for (uint32_t c = 0; c < 3; ++c) {
                if ((s = pw_timewarp_signal(t, size_t(bone), c, v.data(), n, detail::length())) != PW_OK) return detail::fail(s);
                result.setBand0(size_t(bone), c, v.data(), times.data());
            }
        m_vPathResult.clear();
        for (size_t i = 0; i < n; ++i) m_vPathResult.push_back(MYPOINT{times[i], v[i]});
        return IE_S_OK;
    }

    posewarp::TimeWarp m_warp;
    ieResult m_status = IE_E_FAIL;
};

}  // namespace IE

#endif  // POSEWARP_INSTINCT_HPP
