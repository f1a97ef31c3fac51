// The Instinct stand-in's functions.
#include "ie.h"

#include <algorithm>

namespace IE {

void QuatLerp(QUATERNION* out, const QUATERNION* a, const QUATERNION* b, float t) {
    float d = QuatDotProduct(a, b);
    float s = d < 0.0f ? -1.0f : 1.0f;
    QUATERNION r;
    r.x = a->x + (s * b->x - a->x) * t;
    r.y = a->y + (s * b->y - a->y) * t;
    r.z = a->z + (s * b->z - a->z) * t;
    r.w = a->w + (s * b->w - a->w) * t;
    float l = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w);
    out->x = r.x / l;
    out->y = r.y / l;
    out->z = r.z / l;
    out->w = r.w / l;
}

float QuatDotProduct(const QUATERNION* a, const QUATERNION* b) {
    return a->x * b->x + a->y * b->y + a->z * b->z + a->w * b->w;
}

Arena::~Arena() { arena_free_all(); }

Arena& arena() {
    static Arena a;
    return a;
}

void arena_free_all() {
    Arena& a = arena();
    for (size_t i = 0; i < a.ptrs.size(); ++i) a.dels[i](a.ptrs[i]);
    a.ptrs.clear();
    a.dels.clear();
}

void out_of_bounds(const char* where, long index, long size) {
    throw std::runtime_error(std::string(where) + ": the original reads index " + std::to_string(index) +
                             " of an array of " + std::to_string(size));
}

namespace Models {

float IAnimation::getLength() const {
    float len = 0.0f;
    for (auto& t : rot)
        if (!t.empty()) len = std::max(len, t.back().time);
    for (auto& t : pos)
        if (!t.empty()) len = std::max(len, t.back().time);
    return len;
}

// Binary search for the keys around m_time, then QuatLerp; clamped at the ends.
ieResult IAnimation::getRotation(ieUInt16 bone, QUATERNION* out) const {
    if (bone >= rot.size() || rot[bone].empty()) return IE_E_FAIL;
    const auto& k = rot[bone];
    if (m_time <= k.front().time) {
        *out = k.front().rot;
        return IE_S_OK;
    }
    if (m_time >= k.back().time) {
        *out = k.back().rot;
        return IE_S_OK;
    }
    size_t hi = std::upper_bound(k.begin(), k.end(), m_time, [](float t, const RotKey& r) { return t < r.time; }) -
                k.begin();
    size_t lo = hi - 1;
    float f = (m_time - k[lo].time) / (k[hi].time - k[lo].time);
    QuatLerp(out, &k[lo].rot, &k[hi].rot, f);
    return IE_S_OK;
}

ieResult IAnimation::getPosition(ieUInt16 bone, VECTOR* out) const {
    if (bone >= pos.size() || pos[bone].empty()) {
        *out = VECTOR{0.0f, 0.0f, 0.0f};
        return IE_S_OK;
    }
    const auto& k = pos[bone];
    if (m_time <= k.front().time) {
        *out = k.front().pos;
        return IE_S_OK;
    }
    if (m_time >= k.back().time) {
        *out = k.back().pos;
        return IE_S_OK;
    }
    size_t hi = std::upper_bound(k.begin(), k.end(), m_time, [](float t, const PosKey& r) { return t < r.time; }) -
                k.begin();
    size_t lo = hi - 1;
    float f = (m_time - k[lo].time) / (k[hi].time - k[lo].time);
    out->x = k[lo].pos.x + (k[hi].pos.x - k[lo].pos.x) * f;
    out->y = k[lo].pos.y + (k[hi].pos.y - k[lo].pos.y) * f;
    out->z = k[lo].pos.z + (k[hi].pos.z - k[lo].pos.z) * f;
    return IE_S_OK;
}

}  // namespace Models
}  // namespace IE
