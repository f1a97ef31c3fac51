// posewarp.hpp: header-only C++17 bindings over posewarp.h.
//
// Move-only owners for each handle (the destructor frees), a status-carrying
// Result<T> for engines built without exceptions, and, when <glm/...> is
// available (or POSEWARP_WITH_GLM is defined), conversions to and from
// glm::quat / glm::vec3 through named fields (GLM stores w first or last
// depending on its configuration; posewarp is always x, y, z, w).
//
// Define POSEWARP_NO_EXCEPTIONS to leave out the thin throwing layer
// (`value_or_throw`); it is also left out when exceptions are disabled.
#ifndef POSEWARP_HPP
#define POSEWARP_HPP

#include "posewarp.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#if !defined(POSEWARP_WITH_GLM) && defined(__has_include)
#if __has_include(<glm/gtc/quaternion.hpp>)
#define POSEWARP_WITH_GLM 1
#endif
#endif
#if defined(POSEWARP_WITH_GLM)
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#endif

#if !defined(POSEWARP_NO_EXCEPTIONS) && (defined(__cpp_exceptions) || defined(__EXCEPTIONS))
#include <stdexcept>
#define POSEWARP_HAS_EXCEPTIONS 1
#endif

namespace posewarp {

/// The thread's last error message (set by the failing call).
inline std::string last_error() {
    std::string s(pw_last_error(nullptr, 0), '\0');
    if (!s.empty()) pw_last_error(&s[0], s.size() + 1);
    return s;
}

/// A status and, on failure, the library's message.
struct Status {
    pw_status code = PW_OK;
    std::string message;
    bool ok() const { return code == PW_OK; }
    explicit operator bool() const { return ok(); }
    const char* name() const { return pw_status_name(code); }
    static Status from(pw_status s) { return s == PW_OK ? Status{} : Status{s, last_error()}; }
};

/// A value or the status that prevented it: no exceptions needed.
template <class T>
class Result {
public:
    Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit on purpose
    Result(Status status) : status_(std::move(status)) {}  // NOLINT
    bool ok() const { return status_.ok(); }
    explicit operator bool() const { return ok(); }
    const Status& status() const { return status_; }
    T& value() & { return value_; }
    T&& value() && { return std::move(value_); }
    const T& value() const& { return value_; }
#if defined(POSEWARP_HAS_EXCEPTIONS)
    /// The value, or a std::runtime_error with the library's message.
    T value_or_throw() && {
        if (!ok()) throw std::runtime_error(std::string(status_.name()) + ": " + status_.message);
        return std::move(value_);
    }
#endif

private:
    T value_{};
    Status status_{};
};

#if defined(POSEWARP_WITH_GLM)
inline glm::quat to_glm(pw_quat q) { return glm::quat(q.w, q.x, q.y, q.z); }  // glm::quat(w, x, y, z)
inline pw_quat from_glm(const glm::quat& q) { return pw_quat{q.x, q.y, q.z, q.w}; }
inline glm::vec3 to_glm(pw_vec3 v) { return glm::vec3(v.x, v.y, v.z); }
inline pw_vec3 from_glm(const glm::vec3& v) { return pw_vec3{v.x, v.y, v.z}; }
#endif

namespace detail {
template <class H, void (*Free)(H*)>
class Handle {
public:
    Handle() = default;
    explicit Handle(H* h) : h_(h) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : h_(std::exchange(o.h_, nullptr)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            Free(h_);
            h_ = std::exchange(o.h_, nullptr);
        }
        return *this;
    }
    ~Handle() { Free(h_); }
    H* get() const { return h_; }
    explicit operator bool() const { return h_ != nullptr; }
    /// Gives up ownership; the caller frees.
    H* release() { return std::exchange(h_, nullptr); }

private:
    H* h_ = nullptr;
};
}  // namespace detail

/// A read-only view of a handle owned elsewhere (for APIs that take `const T*`).
template <class H>
struct View {
    const H* handle = nullptr;
};

/// A keyframe clip or pose (the original's IAnimation).
class Clip : public detail::Handle<pw_clip, pw_clip_free> {
public:
    using Handle::Handle;
    /// A built-in clip: "walk", "run", "stoop", "crouch", "arms_raised", "sad", "enthusiastic".
    static Result<Clip> builtin(const char* name) {
        pw_clip* c = nullptr;
        Status s = Status::from(pw_clip_builtin(name, &c));
        if (!s) return s;
        return Clip(c);
    }
    static Result<Clip> pose(const std::vector<pw_quat>& rotations) {
        pw_clip* c = nullptr;
        Status s = Status::from(pw_clip_new_pose(rotations.data(), rotations.size(), &c));
        if (!s) return s;
        return Clip(c);
    }
    static Result<Clip> from_tracks(const std::vector<pw_track>& tracks) {
        pw_clip* c = nullptr;
        Status s = Status::from(pw_clip_new(tracks.data(), tracks.size(), &c));
        if (!s) return s;
        return Clip(c);
    }
    size_t bone_count() const {
        size_t n = 0;
        pw_clip_bone_count(get(), &n);
        return n;
    }
    float duration() const {
        float d = 0;
        pw_clip_duration(get(), &d);
        return d;
    }
    Status rotation(size_t bone, float time, pw_quat& out) const {
        return Status::from(pw_clip_rotation(get(), bone, time, &out));
    }
    Status position(size_t bone, float time, pw_vec3& out) const {
        return Status::from(pw_clip_position(get(), bone, time, &out));
    }
    Status rotations(float time, std::vector<pw_quat>& out) const {
        out.resize(bone_count());
        return Status::from(pw_clip_rotations(get(), time, out.data(), out.size()));
    }
    Result<Clip> pose_at(float time) const {
        pw_clip* c = nullptr;
        Status s = Status::from(pw_clip_pose_at(get(), time, &c));
        if (!s) return s;
        return Clip(c);
    }
    View<pw_clip> view() const { return {get()}; }
};

/// The sampled bank and its Euler signals (the original's CMorphData).
class MorphData : public detail::Handle<pw_morph_data, pw_morph_data_free> {
public:
    using Handle::Handle;
    static Result<MorphData> from_clip(const Clip& clip, const pw_sample_window* window = nullptr,
                                       pw_mode mode = PW_MODE_CLEAN) {
        pw_morph_data* m = nullptr;
        Status s = Status::from(pw_morph_data_new(clip.get(), window, mode, &m));
        if (!s) return s;
        return MorphData(m);
    }
    size_t sample_count() const {
        size_t n = 0;
        pw_morph_data_sample_count(get(), &n);
        return n;
    }
    size_t band_count() const {
        size_t n = 0;
        pw_morph_data_band_count(get(), &n);
        return n;
    }
    Status signal(size_t bone, pw_channel channel, std::vector<float>& out) const {
        out.resize(sample_count());
        return Status::from(pw_morph_data_signal(get(), bone, channel, out.data(), out.size()));
    }
    Status band_signal(size_t band, size_t bone, pw_channel channel, std::vector<float>& out) const {
        out.resize(sample_count());
        return Status::from(pw_morph_data_band_signal(get(), band, bone, channel, out.data(), out.size()));
    }
    Status sample_times(std::vector<float>& out) const {
        out.resize(sample_count());
        return Status::from(pw_morph_data_sample_times(get(), out.data(), out.size()));
    }
    Status set_band_gains(const std::vector<float>& gains) {
        return Status::from(pw_morph_data_set_band_gains(get(), gains.data(), gains.size()));
    }
};

/// A finished pose warp (the original's CWarping). Read from any number of threads.
class Warping : public detail::Handle<pw_warping, pw_warping_free> {
public:
    using Handle::Handle;
    /// Warps `walk` about `pose`; `config` nullptr means the original's defaults.
    static Result<Warping> create(const Clip& walk, const Clip& pose, const pw_warp_config* config = nullptr) {
        pw_warping* w = nullptr;
        Status s = Status::from(pw_warping_new(walk.get(), pose.get(), config, &w));
        if (!s) return s;
        return Warping(w);
    }
    size_t bone_count() const {
        size_t n = 0;
        pw_warping_bone_count(get(), &n);
        return n;
    }
    float weight(float time) const {
        float w = 0;
        pw_warping_weight(get(), time, &w);
        return w;
    }
    Status rotation(pw_source source, size_t bone, float time, pw_quat& out) const {
        return Status::from(pw_warping_rotation(get(), source, bone, time, &out));
    }
    Status position(pw_source source, size_t bone, float time, pw_vec3& out) const {
        return Status::from(pw_warping_position(get(), source, bone, time, &out));
    }
    /// Every bone at `time`; `out` is resized to the bone count.
    Status rotations(pw_source source, float time, std::vector<pw_quat>& out) const {
        out.resize(bone_count());
        return Status::from(pw_warping_rotations(get(), source, time, out.data(), out.size()));
    }
    Status positions(pw_source source, float time, std::vector<pw_vec3>& out) const {
        out.resize(bone_count());
        return Status::from(pw_warping_positions(get(), source, time, out.data(), out.size()));
    }
    Status low_pass_rotation(size_t bone, size_t band, float time, pw_quat& out) const {
        return Status::from(pw_warping_low_pass_rotation(get(), bone, band, time, &out));
    }
    Status set_band_gains(const std::vector<float>& gains) {
        return Status::from(pw_warping_set_band_gains(get(), gains.data(), gains.size()));
    }
    Result<MorphData> morph_data(pw_morph_role role) const {
        pw_morph_data* m = nullptr;
        Status s = Status::from(pw_warping_morph_data(get(), role, &m));
        if (!s) return s;
        return MorphData(m);
    }
#if defined(POSEWARP_WITH_GLM)
    Status rotations(pw_source source, float time, std::vector<glm::quat>& out) const {
        std::vector<pw_quat> raw;
        Status s = rotations(source, time, raw);
        if (!s) return s;
        out.clear();
        for (const pw_quat& q : raw) out.push_back(to_glm(q));
        return s;
    }
#endif
};

/// Bone names, parents and rest offsets.
class Skeleton : public detail::Handle<pw_skeleton, pw_skeleton_free> {
public:
    using Handle::Handle;
    static Result<Skeleton> builtin() {
        pw_skeleton* s = nullptr;
        Status st = Status::from(pw_skeleton_builtin(&s));
        if (!st) return st;
        return Skeleton(s);
    }
    size_t bone_count() const {
        size_t n = 0;
        pw_skeleton_bone_count(get(), &n);
        return n;
    }
    std::string name(size_t bone) const {
        const char* n = nullptr;
        return pw_skeleton_bone_name(get(), bone, &n) == PW_OK ? std::string(n) : std::string();
    }
    int parent(size_t bone) const {
        int32_t p = -1;
        pw_skeleton_parent(get(), bone, &p);
        return p;
    }
    /// Joint positions in model space; `root` replaces the root's rest offset.
    Status joint_positions(const std::vector<pw_quat>& local, const pw_vec3* root, std::vector<pw_vec3>& out) const {
        out.resize(bone_count());
        return Status::from(
            pw_skeleton_joint_positions(get(), local.data(), local.size(), root, out.data(), out.size()));
    }
};

/// One signal set time warped onto another (the original's CSederberg).
class TimeWarp : public detail::Handle<pw_timewarp, pw_timewarp_free> {
public:
    using Handle::Handle;
    static Result<TimeWarp> create(const MorphData& target, const MorphData& source,
                                   const pw_timewarp_params* params = nullptr) {
        pw_timewarp* t = nullptr;
        Status s = Status::from(pw_timewarp_new(target.get(), source.get(), params, &t));
        if (!s) return s;
        return TimeWarp(t);
    }
    /// As create, with the arithmetic of `mode` (PW_MODE_LEGACY: the original's CSederberg).
    static Result<TimeWarp> create(const MorphData& target, const MorphData& source, pw_mode mode,
                                   const pw_timewarp_params* params = nullptr) {
        pw_timewarp* t = nullptr;
        Status s = Status::from(pw_timewarp_new_with_mode(target.get(), source.get(), params, mode, &t));
        if (!s) return s;
        return TimeWarp(t);
    }
    Status path(size_t bone, pw_channel channel, std::vector<pw_index_pair>& out) const {
        size_t n = 0;
        Status s = Status::from(pw_timewarp_path_length(get(), bone, channel, &n));
        if (!s) return s;
        out.resize(n);
        return Status::from(pw_timewarp_path(get(), bone, channel, out.data(), out.size()));
    }
};

}  // namespace posewarp

#endif  // POSEWARP_HPP
