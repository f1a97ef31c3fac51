// A minimal stand-in for the Instinct engine: just what the thesis's code uses.
// Not part of the transcription proper; written for it (see RECONSTRUCTION.md).
#pragma once
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#define IE_TRACE

namespace IE {
typedef int32_t ieResult;
typedef int16_t ieInt16;
typedef uint16_t ieUInt16;
typedef const char* ieConstStr;
const ieResult IE_S_OK = 0;
const ieResult IE_E_FAIL = -1;
inline bool Failed(ieResult r) { return r < 0; }

struct QUATERNION {
    float x, y, z, w;
};
struct VECTOR {
    float x, y, z;
};

// Shortest-arc normalised LERP (thesis 5.3).
void QuatLerp(QUATERNION* out, const QUATERNION* a, const QUATERNION* b, float t);
float QuatDotProduct(const QUATERNION* a, const QUATERNION* b);
// Instinct's default tolerance is not in the listing; bendingWork2 calls the
// two-argument form. 1e-6, the tolerance the listing passes elsewhere, is a guess.
inline bool FloatAlmostEquals(float a, float b, float eps = 0.000001f) { return std::fabs(a - b) <= eps; }

// Every array the transcription allocates goes through here and is freed
// together at the end of a run (the original leaks; CMorphData::shutdown is missing).
struct Arena {
    std::vector<void (*)(void*)> dels;
    std::vector<void*> ptrs;
    ~Arena();
};
Arena& arena();
template <class T>
T* ieNewArrayImpl(size_t n) {
    T* p = new T[n]();
    arena().ptrs.push_back(p);
    arena().dels.push_back([](void* q) { delete[] static_cast<T*>(q); });
    return p;
}
#define ieNewDataArray(T, n) ::IE::ieNewArrayImpl<T>(static_cast<size_t>(n))
#define ieNewArray(T, n) ::IE::ieNewArrayImpl<T>(static_cast<size_t>(n))
void arena_free_all();

// Checked indexing for the places the original reads past the end of an
// array: the stand-in reports instead of reading out of bounds.
[[noreturn]] void out_of_bounds(const char* where, long index, long size);

template <class T>
class CEntityComponentRef {
public:
    CEntityComponentRef() : m_p(nullptr) {}
    explicit CEntityComponentRef(T* p) : m_p(p) {}
    T* operator->() const { return m_p; }
    T* get() const { return m_p; }

private:
    T* m_p;
};

namespace Models {
// IAnimation over a keyframe clip: per bone rotation and position keys;
// setTime clamps to the keys (Instinct's own looping is done by CWarping::setTime).
class IAnimation {
public:
    struct RotKey {
        float time;
        QUATERNION rot;
    };
    struct PosKey {
        float time;
        VECTOR pos;
    };
    std::vector<std::vector<RotKey>> rot;
    std::vector<std::vector<PosKey>> pos;
    float m_time = 0.0f;

    ieResult setTime(float t) {
        m_time = t;
        return IE_S_OK;
    }
    float getTime() const { return m_time; }
    float getLocalTime() const { return m_time; }
    float getLength() const;
    ieUInt16 getNumBones() const { return static_cast<ieUInt16>(rot.size()); }
    ieResult getRotation(ieUInt16 bone, QUATERNION* out) const;
    ieResult getPosition(ieUInt16 bone, VECTOR* out) const;
};
}  // namespace Models
}  // namespace IE
