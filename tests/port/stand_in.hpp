// A posewarp clip as the transcription's Instinct stand-in animation
// (tests/legacy/cpp/ie/ie.h): every rotation key, and positions at the same
// times. Shared by the programs built on the transcription.
#pragma once
#include <utility>
#include <vector>

#include "ie.h"
#include "posewarp.hpp"

inline bool toAnimation(const posewarp::Clip& c, IE::Models::IAnimation& a) {
    using IE::QUATERNION;
    using IE::VECTOR;
    using IE::Models::IAnimation;
    auto bones = c.bone_count();
    if (!bones) return false;
    for (size_t b = 0; b < bones.value(); ++b) {
        auto n = c.key_count(b);
        auto has = c.has_positions(b);
        if (!n || !has) return false;
        std::vector<IAnimation::RotKey> r;
        std::vector<IAnimation::PosKey> p;
        for (size_t k = 0; k < n.value(); ++k) {
            auto t = c.key_time(b, k);
            if (!t) return false;
            auto q = c.rotation(b, t.value());
            auto v = c.position(b, t.value());
            if (!q || !v) return false;
            r.push_back({t.value(), QUATERNION{q.value().x, q.value().y, q.value().z, q.value().w}});
            if (has.value()) p.push_back({t.value(), VECTOR{v.value().x, v.value().y, v.value().z}});
        }
        a.rot.push_back(std::move(r));
        a.pos.push_back(std::move(p));
    }
    return true;
}
