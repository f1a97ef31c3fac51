// posewarp.hpp: header-only C++17 bindings over posewarp.h.
//
// Move-only owners for each handle (the destructor frees), a status-carrying
// Result<T> for engines built without exceptions (every call that can fail
// returns a Status or a Result; none swallows an error), every function of
// posewarp.h reachable (tests/header.rs checks), and, when <glm/...> is
// available (or POSEWARP_WITH_GLM is defined), conversions to and from
// glm::quat / glm::vec3 through named fields (GLM stores w first or last
// depending on its configuration; posewarp is always x, y, z, w).
//
// Thread safety is posewarp.h's rule: every owner but FeetContext wraps an
// immutable handle that any number of threads may use through its const
// members at once; a FeetContext belongs to one thread at a time; moving or
// destroying an owner must not race with its use.
//
// Define POSEWARP_NO_EXCEPTIONS to leave out the thin throwing layer
// (`value_or_throw`); it is also left out when exceptions are disabled.
#ifndef POSEWARP_HPP
#define POSEWARP_HPP

#include "posewarp.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <optional>
#include <string>
#include <type_traits>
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

/// A status and, on failure, the library's message. [[nodiscard]]: a call
/// that returns one cannot be ignored without the compiler saying so.
struct [[nodiscard]] Status {
    pw_status code = PW_OK;
    std::string message;
    bool ok() const { return code == PW_OK; }
    explicit operator bool() const { return ok(); }
    const char* name() const { return pw_status_name(code); }
    static Status from(pw_status s) { return s == PW_OK ? Status{} : Status{s, last_error()}; }
};

namespace detail {
/// value() of a failed Result: a programming error, never a default-made
/// value. Throws std::logic_error where exceptions are on; otherwise prints
/// the status and aborts (as std::optional::value does without exceptions).
[[noreturn]] inline void bad_result_access(const Status& s) {
#if defined(POSEWARP_HAS_EXCEPTIONS)
    throw std::logic_error(std::string("posewarp::Result::value() of a failed result: ") + s.name() + ": " +
                           s.message);
#else
    std::fprintf(stderr, "posewarp::Result::value() of a failed result: %s: %s\n", s.name(), s.message.c_str());
    std::abort();
#endif
}
}  // namespace detail

/// A value or the status that prevented it: no exceptions needed. Check ok()
/// before value(): value() of a failed result throws std::logic_error (or,
/// without exceptions, aborts); value_or() gives a fallback instead.
template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit on purpose
    Result(Status status) : status_(std::move(status)) {}  // NOLINT
    bool ok() const { return value_.has_value(); }
    explicit operator bool() const { return ok(); }
    const Status& status() const { return status_; }
    T& value() & { return checked(), *value_; }
    T&& value() && { return checked(), std::move(*value_); }
    const T& value() const& { return checked(), *value_; }
    /// The value, or `fallback` when the call failed.
    T value_or(T fallback) const& { return ok() ? *value_ : std::move(fallback); }
#if defined(POSEWARP_HAS_EXCEPTIONS)
    /// The value, or a std::runtime_error with the library's message.
    T value_or_throw() && {
        if (!ok()) throw std::runtime_error(std::string(status_.name()) + ": " + status_.message);
        return std::move(*value_);
    }
#endif

private:
    void checked() const {
        if (!value_) detail::bad_result_access(status_);
    }
    std::optional<T> value_;
    Status status_{};
};

/// A read-only view of `size` elements at `data` (C++17 has no std::span):
/// made from a std::vector, an array, a braced list or a pointer and a count.
/// Inputs are copied by the call they are passed to.
template <class T>
class Span {
public:
    constexpr Span() = default;
    constexpr Span(const T* data, size_t size) : data_(data), size_(size) {}
    Span(const std::vector<T>& v) : data_(v.data()), size_(v.size()) {}  // NOLINT: implicit on purpose
    constexpr Span(std::initializer_list<T> l) : data_(l.begin()), size_(l.size()) {}  // NOLINT
    template <size_t N>
    constexpr Span(const T (&a)[N]) : data_(a), size_(N) {}  // NOLINT
    constexpr const T* data() const { return size_ ? data_ : nullptr; }
    constexpr size_t size() const { return size_; }
    constexpr bool empty() const { return size_ == 0; }
    constexpr const T* begin() const { return data_; }
    constexpr const T* end() const { return data_ + size_; }

private:
    const T* data_ = nullptr;
    size_t size_ = 0;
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

/// The value a C getter wrote, or the status it failed with. `v` is taken by
/// reference: it is read here, after the call in the other argument wrote it
/// (the order in which arguments are evaluated is unspecified).
template <class T>
Result<T> value(pw_status s, const T& v) {
    if (s != PW_OK) return Status::from(s);
    return v;
}

/// A new owner of the handle a C constructor wrote, or the status it failed
/// with (`h` by reference, as for `value`).
template <class Owner, class H>
Result<Owner> owned(pw_status s, H* const& h) {
    if (s != PW_OK) return Status::from(s);
    return Owner(h);
}

/// The library's list pattern (out, count, &needed) into a vector: the
/// length first, then the data.
template <class T, class F>
Status list(std::vector<T>& out, F call) {
    size_t n = 0;
    pw_status s = call(nullptr, 0, &n);
    if (s != PW_OK) return Status::from(s);
    out.resize(n);
    return Status::from(call(out.data(), out.size(), &n));
}

/// The same for a string (the library counts its NUL).
template <class F>
Result<std::string> text(F call) {
    std::vector<char> buf;
    Status s = list(buf, call);
    if (!s) return s;
    return std::string(buf.data(), buf.empty() ? 0 : buf.size() - 1);
}
}  // namespace detail

/// The library version, "MAJOR.MINOR.PATCH".
inline const char* version() { return pw_version(); }
/// The name of a status code ("PW_OK", ...).
inline const char* status_name(pw_status s) { return pw_status_name(s); }
/// The original's warp configuration: 15 Hz over 2.0 .. 6.0 s, schedule (2.0, 3.5, 4.5, 6.0).
inline pw_warp_config default_config() { return pw_warp_config_default(); }
/// The original's sampling window: 15 Hz over 2.0 .. 6.0 s.
inline pw_sample_window default_window() { return pw_sample_window_default(); }
/// The original's time-warp weights.
inline pw_timewarp_params default_timewarp_params() { return pw_timewarp_params_default(); }
/// The library's Euler angles of `q` (q = Ry(heading) Rx(pitch) Rz(bank); see posewarp.h).
inline Result<pw_euler> euler_from_quat(pw_quat q) {
    pw_euler e{};
    return detail::value(pw_euler_from_quat(q, &e), e);
}
/// The unit quaternion Ry(heading) Rx(pitch) Rz(bank) of `e`.
inline Result<pw_quat> quat_from_euler(pw_euler e) {
    pw_quat q{};
    return detail::value(pw_quat_from_euler(e, &q), q);
}

class Skeleton;
class Layer;
class Feet;

/// A keyframe clip or pose (the original's IAnimation).
class Clip : public detail::Handle<pw_clip, pw_clip_free> {
public:
    using Handle::Handle;
    /// A built-in clip: "walk", "run", "stoop", "crouch", "arms_raised", "sad", "enthusiastic".
    static Result<Clip> builtin(const char* name) {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(pw_clip_builtin(name, &c), c);
    }
    static Result<Clip> pose(Span<pw_quat> rotations) {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(pw_clip_new_pose(rotations.data(), rotations.size(), &c), c);
    }
    static Result<Clip> from_tracks(Span<pw_track> tracks) {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(pw_clip_new(tracks.data(), tracks.size(), &c), c);
    }
    Result<size_t> bone_count() const {
        size_t n = 0;
        return detail::value(pw_clip_bone_count(get(), &n), n);
    }
    Result<float> duration() const {
        float d = 0;
        return detail::value(pw_clip_duration(get(), &d), d);
    }
    Result<pw_quat> rotation(size_t bone, float time) const {
        pw_quat q{};
        return detail::value(pw_clip_rotation(get(), bone, time, &q), q);
    }
    Result<pw_vec3> position(size_t bone, float time) const {
        pw_vec3 v{};
        return detail::value(pw_clip_position(get(), bone, time, &v), v);
    }
    Result<bool> has_positions(size_t bone) const {
        bool b = false;
        return detail::value(pw_clip_has_positions(get(), bone, &b), b);
    }
    /// Every bone at `time` (looping); `out` is resized to the bone count.
    Status rotations(float time, std::vector<pw_quat>& out) const {
        Result<size_t> n = bone_count();
        if (!n) return n.status();
        out.resize(n.value());
        return Status::from(pw_clip_rotations(get(), time, out.data(), out.size()));
    }
    Result<size_t> key_count(size_t bone) const {
        size_t n = 0;
        return detail::value(pw_clip_key_count(get(), bone, &n), n);
    }
    /// Time of rotation key `key` of `bone` (for BVH, key 1 is the Frame Time).
    Result<float> key_time(size_t bone, size_t key) const {
        float t = 0;
        return detail::value(pw_clip_key_time(get(), bone, key, &t), t);
    }
    Result<Clip> pose_at(float time) const {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(pw_clip_pose_at(get(), time, &c), c);
    }
    Result<Clip> range(float start, float end) const {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(pw_clip_range(get(), start, end, &c), c);
    }
    /// This clip, made on `from`, reordered onto `to` by bone name.
    Result<Clip> remap(const Skeleton& from, const Skeleton& to) const;
    /// The motion equaliser: band k scaled by gains[k] (`window` nullptr: the default).
    Result<Clip> equalise(Span<float> gains, const pw_sample_window* window = nullptr,
                          pw_mode mode = PW_MODE_CLEAN) const {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(pw_clip_equalise(get(), window, gains.data(), gains.size(), mode, &c), c);
    }
    /// The time-warped blend of `a` and `b` (walk + run -> jog); w = 0 is b, 1 is a.
    static Result<Clip> blend_timewarped(const Clip& a, const pw_sample_window& a_window, const Clip& b,
                                         const pw_sample_window& b_window, float w,
                                         const pw_timewarp_params* params = nullptr) {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(
            pw_clip_blend_timewarped(a.get(), &a_window, b.get(), &b_window, w, params, &c), c);
    }
};

/// Bone names, parents and rest offsets.
class Skeleton : public detail::Handle<pw_skeleton, pw_skeleton_free> {
public:
    using Handle::Handle;
    static Result<Skeleton> builtin() {
        pw_skeleton* s = nullptr;
        return detail::owned<Skeleton>(pw_skeleton_builtin(&s), s);
    }
    /// One bone of a new skeleton: its name, its parent (-1 for a root) and
    /// its rest offset from the parent's joint.
    struct Bone {
        std::string name;
        int32_t parent;
        pw_vec3 offset;
    };
    /// Parents must come before their children; names unique.
    static Result<Skeleton> create(Span<Bone> bones) {
        std::vector<const char*> names;
        std::vector<int32_t> parents;
        std::vector<pw_vec3> offsets;
        for (const Bone& b : bones) {
            names.push_back(b.name.c_str());
            parents.push_back(b.parent);
            offsets.push_back(b.offset);
        }
        pw_skeleton* s = nullptr;
        return detail::owned<Skeleton>(
            pw_skeleton_new(names.data(), parents.data(), offsets.data(), bones.size(), &s), s);
    }
    Result<size_t> bone_count() const {
        size_t n = 0;
        return detail::value(pw_skeleton_bone_count(get(), &n), n);
    }
    Result<std::string> name(size_t bone) const {
        return detail::text([&](char* p, size_t n, size_t* m) { return pw_skeleton_bone_name(get(), bone, p, n, m); });
    }
    Result<size_t> find(const char* name) const {
        size_t i = 0;
        return detail::value(pw_skeleton_find_bone(get(), name, &i), i);
    }
    /// The parent of `bone`, -1 for a root.
    Result<int32_t> parent(size_t bone) const {
        int32_t p = -1;
        return detail::value(pw_skeleton_parent(get(), bone, &p), p);
    }
    Result<pw_vec3> rest_offset(size_t bone) const {
        pw_vec3 v{};
        return detail::value(pw_skeleton_rest_offset(get(), bone, &v), v);
    }
    /// Model-space transforms into the caller's buffer (the per-frame call:
    /// no allocation): `count` at least the bone count; `root` (nullptr: the
    /// rest offset) places the root bones.
    Status model_transforms(Span<pw_quat> local, const pw_vec3* root, pw_transform* out, size_t count) const {
        return Status::from(pw_skeleton_model_transforms(get(), local.data(), local.size(), root, out, count));
    }
    /// Joint positions in model space (for drawing: it allocates the transforms).
    Status joint_positions(Span<pw_quat> local, const pw_vec3* root, std::vector<pw_vec3>& out) const {
        Result<size_t> n = bone_count();
        if (!n) return n.status();
        std::vector<pw_transform> model(n.value());
        Status s = model_transforms(local, root, model.data(), model.size());
        if (!s) return s;
        out.clear();
        for (const pw_transform& t : model) out.push_back(t.position);
        return s;
    }
};

inline Result<Clip> Clip::remap(const Skeleton& from, const Skeleton& to) const {
    pw_clip* c = nullptr;
    return detail::owned<Clip>(pw_clip_remap(get(), from.get(), to.get(), &c), c);
}

/// A skeleton and a clip read from a file.
struct Loaded {
    Skeleton skeleton;
    Clip clip;
};

#if defined(POSEWARP_FEATURE_IO)
namespace detail {
inline Result<Loaded> loaded(pw_status s, pw_skeleton* sk, pw_clip* c) {
    if (s != PW_OK) return Status::from(s);
    return Loaded{Skeleton(sk), Clip(c)};
}
}  // namespace detail

/// BVH files: load (skeleton + one key per frame) and save.
namespace bvh {
inline Result<Loaded> load_file(const char* path) {
    pw_skeleton* s = nullptr;
    pw_clip* c = nullptr;
    pw_status st = pw_bvh_load_file(path, &s, &c);
    return detail::loaded(st, s, c);
}
inline Result<Loaded> load_memory(Span<uint8_t> data, const char* name = "memory") {
    pw_skeleton* s = nullptr;
    pw_clip* c = nullptr;
    pw_status st = pw_bvh_load_memory(data.data(), data.size(), name, &s, &c);
    return detail::loaded(st, s, c);
}
inline Status save_clip(const char* path, const Skeleton& skeleton, const Clip& clip, float rate) {
    return Status::from(pw_bvh_save_clip(path, skeleton.get(), clip.get(), rate));
}
/// A live layer at fixed weights, with the feet pass when `feet` is not
/// nullptr, baked over `window` (defined after Layer and Feet).
Status save_layer(const char* path, const Skeleton& skeleton, const Layer& layer, Span<float> weights,
                  const Feet* feet, const pw_sample_window& window);
}  // namespace bvh

/// glTF 2.0 files (.gltf, .glb): one animation of the first skin.
namespace gltf {
/// `animation` by name, or nullptr to take `index`.
inline Result<Loaded> load_file(const char* path, const char* animation = nullptr, size_t index = 0) {
    pw_skeleton* s = nullptr;
    pw_clip* c = nullptr;
    pw_status st = pw_gltf_load_file(path, animation, index, &s, &c);
    return detail::loaded(st, s, c);
}
inline Result<Loaded> load_memory(Span<uint8_t> data, const char* name = "memory",
                                  const char* animation = nullptr, size_t index = 0) {
    pw_skeleton* s = nullptr;
    pw_clip* c = nullptr;
    pw_status st = pw_gltf_load_memory(data.data(), data.size(), name, animation, index, &s, &c);
    return detail::loaded(st, s, c);
}
inline Result<size_t> animation_count(const char* path) {
    size_t n = 0;
    return detail::value(pw_gltf_animation_count(path, &n), n);
}
inline Result<std::string> animation_name(const char* path, size_t index) {
    return detail::text([&](char* p, size_t n, size_t* m) { return pw_gltf_animation_name(path, index, p, n, m); });
}
/// Saves `clip` on `skeleton` as glTF 2.0 (.glb or .gltf by the extension), baked at `rate` Hz.
inline Status save_clip(const char* path, const Skeleton& skeleton, const Clip& clip, float rate) {
    return Status::from(pw_gltf_save_clip(path, skeleton.get(), clip.get(), rate));
}
/// Bakes a live layer at `weights` (with the feet pass when `feet` is given)
/// over `window` into a glTF 2.0 file (defined after Layer and Feet).
Status save_layer(const char* path, const Skeleton& skeleton, const Layer& layer, Span<float> weights,
                  const Feet* feet, const pw_sample_window& window);
/// The same bake into the user's own glTF: `source` written to `path` with
/// everything in it kept and the bake added as the animation `name`
/// (bones matched by name to the skin's joints; defined after Layer and Feet).
Status save_layer_into(const char* source, const char* path, const char* name, const Skeleton& skeleton,
                       const Layer& layer, Span<float> weights, const Feet* feet, const pw_sample_window& window);
}  // namespace gltf
#endif

/// The per-frame calls as ozz-style jobs: fill a pw_layer_job or a
/// pw_feet_job (plain inputs and outputs, the caller's buffers), validate, run.
inline Status validate_job(const pw_layer_job& job) { return Status::from(pw_layer_job_validate(&job)); }
inline Status run_job(const pw_layer_job& job) { return Status::from(pw_layer_job_run(&job)); }
inline Status validate_job(const pw_feet_job& job) { return Status::from(pw_feet_job_validate(&job)); }
inline Status run_job(const pw_feet_job& job) { return Status::from(pw_feet_job_run(&job)); }
/// One character's locomotion frame (gait blend, style on top, stride; the feet job after).
inline Status run_job(const pw_gait_job& job) { return Status::from(pw_gait_job_run(&job)); }

/// An additive pose (Layer::evaluate_additive) onto the engine's own local
/// pose in place: base[b] = base[b] * additive[b], normalised.
inline Status apply_additive(pw_quat* base, const pw_quat* additive, size_t count) {
    return Status::from(pw_apply_additive(base, additive, count));
}

/// The sampled bank and its Euler signals (the original's CMorphData).
class MorphData : public detail::Handle<pw_morph_data, pw_morph_data_free> {
public:
    using Handle::Handle;
    static Result<MorphData> from_clip(const Clip& clip, const pw_sample_window* window = nullptr,
                                       pw_mode mode = PW_MODE_CLEAN) {
        pw_morph_data* m = nullptr;
        return detail::owned<MorphData>(pw_morph_data_new(clip.get(), window, mode, &m), m);
    }
    Result<size_t> bone_count() const {
        size_t n = 0;
        return detail::value(pw_morph_data_bone_count(get(), &n), n);
    }
    Result<size_t> sample_count() const {
        size_t n = 0;
        return detail::value(pw_morph_data_sample_count(get(), &n), n);
    }
    Result<size_t> band_count() const {
        size_t n = 0;
        return detail::value(pw_morph_data_band_count(get(), &n), n);
    }
    Result<pw_sample_window> window() const {
        pw_sample_window w{};
        return detail::value(pw_morph_data_window(get(), &w), w);
    }
    Status sample_times(std::vector<float>& out) const {
        return detail::list(out, [&](float* p, size_t n, size_t* m) { return pw_morph_data_sample_times(get(), p, n, m); });
    }
    Status signal(size_t bone, pw_channel channel, std::vector<float>& out) const {
        return detail::list(
            out, [&](float* p, size_t n, size_t* m) { return pw_morph_data_signal(get(), bone, channel, p, n, m); });
    }
    Status band_signal(size_t bone, size_t band, pw_channel channel, std::vector<float>& out) const {
        return detail::list(out, [&](float* p, size_t n, size_t* m) {
            return pw_morph_data_band_signal(get(), bone, band, channel, p, n, m);
        });
    }
    Status low_pass_signal(size_t bone, size_t band, pw_channel channel, std::vector<float>& out) const {
        return detail::list(out, [&](float* p, size_t n, size_t* m) {
            return pw_morph_data_low_pass_signal(get(), bone, band, channel, p, n, m);
        });
    }
    Result<pw_quat> rotation(size_t bone, size_t sample) const {
        pw_quat q{};
        return detail::value(pw_morph_data_rotation(get(), bone, sample, &q), q);
    }
    Result<pw_quat> low_pass_rotation(size_t bone, size_t band, float time) const {
        pw_quat q{};
        return detail::value(pw_morph_data_low_pass_rotation(get(), bone, band, time, &q), q);
    }
    Result<pw_quat> pass_band_rotation(size_t bone, float time) const {
        pw_quat q{};
        return detail::value(pw_morph_data_pass_band_rotation(get(), bone, time, &q), q);
    }
    /// A new morph data with other band gains; this one is unchanged.
    Result<MorphData> with_band_gains(Span<float> gains) const {
        pw_morph_data* m = nullptr;
        return detail::owned<MorphData>(pw_morph_data_with_band_gains(get(), gains.data(), gains.size(), &m), m);
    }
    /// The gained band sum baked into a clip timed from 0.
    Result<Clip> bake() const {
        pw_clip* c = nullptr;
        return detail::owned<Clip>(pw_morph_data_bake(get(), &c), c);
    }
};

/// A finished pose warp (the original's CWarping). Read from any number of threads.
class Warping : public detail::Handle<pw_warping, pw_warping_free> {
public:
    using Handle::Handle;
    /// Warps `walk` about `pose`; `config` nullptr means the original's defaults.
    static Result<Warping> create(const Clip& walk, const Clip& pose, const pw_warp_config* config = nullptr,
                                  pw_mode mode = PW_MODE_CLEAN) {
        pw_warping* w = nullptr;
        return detail::owned<Warping>(pw_warping_new(walk.get(), pose.get(), config, mode, &w), w);
    }
    /// The arithmetic it was built with.
    Result<pw_mode> mode() const {
        uint32_t m = 0;
        return detail::value(pw_warping_mode(get(), &m), static_cast<pw_mode>(m));
    }
    Result<size_t> bone_count() const {
        size_t n = 0;
        return detail::value(pw_warping_bone_count(get(), &n), n);
    }
    Result<pw_warp_config> config() const {
        pw_warp_config c{};
        return detail::value(pw_warping_config(get(), &c), c);
    }
    Result<float> weight(float time) const {
        float w = 0;
        return detail::value(pw_warping_weight(get(), time, &w), w);
    }
    Result<pw_quat> rotation(pw_source source, size_t bone, float time) const {
        pw_quat q{};
        return detail::value(pw_warping_rotation(get(), source, bone, time, &q), q);
    }
    Result<pw_vec3> position(pw_source source, size_t bone, float time) const {
        pw_vec3 v{};
        return detail::value(pw_warping_position(get(), source, bone, time, &v), v);
    }
    /// Every bone at `time` into the caller's buffer (no allocation): `count` its length.
    Status rotations(pw_source source, float time, pw_quat* out, size_t count) const {
        return Status::from(pw_warping_rotations(get(), source, time, out, count));
    }
    /// Every bone at `time`; `out` is resized to the bone count.
    Status rotations(pw_source source, float time, std::vector<pw_quat>& out) const {
        Result<size_t> n = bone_count();
        if (!n) return n.status();
        out.resize(n.value());
        return rotations(source, time, out.data(), out.size());
    }
    Status positions(pw_source source, float time, std::vector<pw_vec3>& out) const {
        Result<size_t> n = bone_count();
        if (!n) return n.status();
        out.resize(n.value());
        return Status::from(pw_warping_positions(get(), source, time, out.data(), out.size()));
    }
    Result<size_t> sample_count() const {
        size_t n = 0;
        return detail::value(pw_warping_sample_count(get(), &n), n);
    }
    /// The times of the warp's samples (the window's).
    Status sample_times(std::vector<float>& out) const {
        return detail::list(out, [&](float* p, size_t n, size_t* m) { return pw_warping_sample_times(get(), p, n, m); });
    }
    Result<pw_euler> pose_euler(size_t bone) const {
        pw_euler e{};
        return detail::value(pw_warping_pose_euler(get(), bone, &e), e);
    }
    Result<size_t> band_count() const {
        size_t n = 0;
        return detail::value(pw_warping_band_count(get(), &n), n);
    }
    Result<pw_quat> low_pass_rotation(size_t bone, size_t band, float time) const {
        pw_quat q{};
        return detail::value(pw_warping_low_pass_rotation(get(), bone, band, time, &q), q);
    }
    /// Legacy mode: getBlendedWarp(schedule, walk) after init, the table baked again over `walk`.
    Result<Warping> with_legacy_blend(const Clip& walk, const pw_schedule& schedule) const {
        pw_warping* w = nullptr;
        return detail::owned<Warping>(pw_warping_with_legacy_blend(get(), walk.get(), &schedule, &w), w);
    }
    /// Legacy mode: `bone`'s entries of the original's blended table.
    Status legacy_blend_table(size_t bone, std::vector<pw_rotation_key>& out) const {
        return detail::list(
            out, [&](pw_rotation_key* p, size_t n, size_t* m) { return pw_warping_legacy_blend_table(get(), bone, p, n, m); });
    }
    /// A new warping whose PW_SOURCE_PASS_BAND reads the walk's bands with `gains`; this one is unchanged.
    Result<Warping> with_band_gains(Span<float> gains) const {
        pw_warping* w = nullptr;
        return detail::owned<Warping>(pw_warping_with_band_gains(get(), gains.data(), gains.size(), &w), w);
    }
    Result<MorphData> morph_data(pw_morph_role role) const {
        pw_morph_data* m = nullptr;
        return detail::owned<MorphData>(pw_warping_morph_data(get(), role, &m), m);
    }
#if defined(POSEWARP_FEATURE_IO)
    /// Bakes `source` over `window` into a BVH file on `skeleton`.
    Status save_bvh(const char* path, const Skeleton& skeleton, pw_source source, const pw_sample_window& window) const {
        return Status::from(pw_bvh_save_warping(path, skeleton.get(), get(), source, &window));
    }
    /// Bakes `source` over `window` into a glTF 2.0 file (.glb or .gltf) on `skeleton`.
    Status save_gltf(const char* path, const Skeleton& skeleton, pw_source source,
                     const pw_sample_window& window) const {
        return Status::from(pw_gltf_save_warping(path, skeleton.get(), get(), source, &window));
    }
#endif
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

/// The default live-layer configuration: the original's window, the Euler form.
inline pw_layer_config default_layer_config() { return pw_layer_config_default(); }

/// The weight `schedule` gives at `time`, its ramps linear or smooth.
inline Result<float> schedule_weight(const pw_schedule& schedule, float time, pw_ramp ramp = PW_RAMP_LINEAR) {
    float w = 0;
    return detail::value(pw_schedule_weight(&schedule, ramp, time, &w), w);
}

/// A walk prepared for live layers; layers built on it share it.
class LiveWalk : public detail::Handle<pw_live_walk, pw_live_walk_free> {
public:
    using Handle::Handle;
    static Result<LiveWalk> create(const Clip& walk) {
        pw_live_walk* w = nullptr;
        return detail::owned<LiveWalk>(pw_live_walk_new(walk.get(), &w), w);
    }
};

/// The warp as a live layer: any time, a weight per pose, per-bone weights.
class Layer : public detail::Handle<pw_layer, pw_layer_free> {
public:
    using Handle::Handle;
    /// `config` nullptr means default_layer_config().
    static Result<Layer> create(const LiveWalk& walk, Span<const Clip*> poses,
                                const pw_layer_config* config = nullptr) {
        std::vector<const pw_clip*> raw;
        raw.reserve(poses.size());
        for (const Clip* p : poses) raw.push_back(p ? p->get() : nullptr);
        pw_layer* l = nullptr;
        return detail::owned<Layer>(pw_layer_new(walk.get(), raw.data(), raw.size(), config, &l), l);
    }
    /// A pose from another file and that file's skeleton.
    struct NamedPose {
        const Skeleton* skeleton;
        const Clip* pose;
    };
    /// Poses from other files: each pose's bones matched to `skeleton` (the
    /// walk's) by name; PW_UNMATCHED_BONES names the walk's bones a pose lacks.
    static Result<Layer> create_named(const Skeleton& skeleton, const LiveWalk& walk, Span<NamedPose> poses,
                                      const pw_layer_config* config = nullptr) {
        std::vector<const pw_skeleton*> rs;
        std::vector<const pw_clip*> rc;
        for (const NamedPose& p : poses) {
            rs.push_back(p.skeleton ? p.skeleton->get() : nullptr);
            rc.push_back(p.pose ? p.pose->get() : nullptr);
        }
        pw_layer* l = nullptr;
        return detail::owned<Layer>(
            pw_layer_new_named(skeleton.get(), walk.get(), rs.data(), rc.data(), rc.size(), config, &l), l);
    }
    Result<size_t> bone_count() const {
        size_t n = 0;
        return detail::value(pw_layer_counts(get(), &n, nullptr), n);
    }
    Result<size_t> pose_count() const {
        size_t n = 0;
        return detail::value(pw_layer_counts(get(), nullptr, &n), n);
    }
    Result<size_t> bytes() const {
        size_t n = 0;
        return detail::value(pw_layer_bytes(get(), &n), n);
    }
    /// Every bone at `time` into the caller's buffer (the per-frame call: no
    /// allocation). `bone_weights` empty means none (else poses x bones).
    Status evaluate(float time, Span<float> weights, Span<float> bone_weights, pw_quat* out, size_t count) const {
        return Status::from(pw_layer_evaluate(get(), time, weights.data(), weights.size(), bone_weights.data(),
                                              bone_weights.size(), out, count));
    }
    /// Lays the deltas out for evaluate_batch now (its first call does it
    /// otherwise, allocating once): call it at load.
    Status prepare_batch() const { return Status::from(pw_layer_prepare_batch(get())); }
    /// A crowd in one call: character c at times[c], its weights
    /// weights[c * poses ..] and (when not empty) its bone weights
    /// bone_weights[c * poses * bones ..], its rotations into out[c * stride ..]
    /// (each character bit for bit evaluate's; bones in SIMD lanes).
    Status evaluate_batch(Span<float> times, Span<float> weights, Span<float> bone_weights, pw_quat* out,
                          size_t out_count, size_t stride) const {
        return Status::from(pw_layer_evaluate_batch(get(), times.data(), times.size(), weights.data(), weights.size(),
                                                    bone_weights.data(), bone_weights.size(), out, out_count, stride));
    }
    /// As evaluate at a phase in [0, 1) of the walk's cycle (engines that run
    /// for hours keep the phase themselves: a float time loses precision).
    Status evaluate_phase(float phase, Span<float> weights, Span<float> bone_weights, pw_quat* out,
                          size_t count) const {
        return Status::from(pw_layer_evaluate_phase(get(), phase, weights.data(), weights.size(),
                                                    bone_weights.data(), bone_weights.size(), out, count));
    }
    /// The layer as an additive pose at `time` (local space, post-multiplied:
    /// layer = walk * additive); put it on the engine's own pose with apply_additive.
    Status evaluate_additive(float time, Span<float> weights, Span<float> bone_weights, pw_quat* out,
                             size_t count) const {
        return Status::from(pw_layer_evaluate_additive(get(), time, weights.data(), weights.size(),
                                                       bone_weights.data(), bone_weights.size(), out, count));
    }
    /// As evaluate_additive at a phase in [0, 1) of the walk's cycle.
    Status evaluate_additive_phase(float phase, Span<float> weights, Span<float> bone_weights, pw_quat* out,
                                   size_t count) const {
        return Status::from(pw_layer_evaluate_additive_phase(get(), phase, weights.data(), weights.size(),
                                                             bone_weights.data(), bone_weights.size(), out, count));
    }
    /// The phase in [0, 1) of walk time `time`.
    Result<float> phase_of_time(float time) const {
        float p = 0;
        return detail::value(pw_layer_phase_of_time(get(), time, &p), p);
    }
    /// The walk's cycle in seconds.
    Result<float> cycle() const {
        float c = 0;
        return detail::value(pw_layer_info(get(), nullptr, nullptr, &c), c);
    }
    /// The form it was built in.
    Result<pw_layer_form> form() const {
        uint32_t f = 0;
        return detail::value(pw_layer_info(get(), &f, nullptr, nullptr), static_cast<pw_layer_form>(f));
    }
    /// The window its shift was measured over.
    Result<pw_sample_window> window() const {
        pw_sample_window w{};
        return detail::value(pw_layer_info(get(), nullptr, &w, nullptr), w);
    }
};

/// The default feet-pass tolerances.
inline pw_feet_config default_feet_config() { return pw_feet_config_default(); }

/// Foot contacts of a walk and the feet pass after the warp (pelvis drop, leg IK).
class FeetContext;

class Feet : public detail::Handle<pw_feet, pw_feet_free> {
public:
    using Handle::Handle;
    /// `legs` empty: found by bone name. `config` nullptr: the defaults.
    static Result<Feet> create(const Skeleton& skeleton, const Clip& walk, Span<pw_leg> legs = {},
                               const pw_feet_config* config = nullptr) {
        pw_feet* f = nullptr;
        return detail::owned<Feet>(
            pw_feet_new(skeleton.get(), walk.get(), legs.empty() ? nullptr : legs.data(), legs.size(), config, &f), f);
    }
    /// On `layer`'s walk, keeping the warped walk's own footsteps (apply with the layer's weights).
    static Result<Feet> for_layer(const Skeleton& skeleton, const Layer& layer, Span<pw_leg> legs = {},
                                  const pw_feet_config* config = nullptr) {
        pw_feet* f = nullptr;
        return detail::owned<Feet>(
            pw_feet_new_for_layer(skeleton.get(), layer.get(), legs.data(), legs.size(), config, &f), f);
    }
    /// A two-bone IK job alone (the pass's leg solve): corrections in model space.
    static Result<pw_two_bone_ik_result> two_bone_ik(const pw_two_bone_ik& job) {
        pw_two_bone_ik_result r{};
        return detail::value(pw_two_bone_ik_run(&job, &r), r);
    }
    /// As for_layer for a layer evaluated with `bone_weights` (poses x bones): the footing of the masked poses.
    static Result<Feet> for_layer_masked(const Skeleton& skeleton, const Layer& layer, Span<float> bone_weights,
                                         Span<pw_leg> legs = {}, const pw_feet_config* config = nullptr) {
        pw_feet* f = nullptr;
        return detail::owned<Feet>(pw_feet_new_for_layer_masked(skeleton.get(), layer.get(), legs.data(), legs.size(),
                                                                config, bone_weights.data(), bone_weights.size(), &f),
                                   f);
    }
    Status legs(std::vector<pw_leg>& out) const {
        return detail::list(out, [&](pw_leg* p, size_t n, size_t* m) { return pw_feet_legs(get(), p, n, m); });
    }
    /// Leg `leg`'s contacts, in order of their start (sync markers).
    Status contacts(size_t leg, std::vector<pw_contact>& out) const {
        return detail::list(out, [&](pw_contact* p, size_t n, size_t* m) { return pw_feet_contacts(get(), leg, p, n, m); });
    }
    Result<pw_vec3> root_velocity() const {
        pw_vec3 v{};
        return detail::value(pw_feet_root_velocity(get(), &v), v);
    }
    /// Every foot landing and lifting as a phase of the cycle (sync markers), sorted.
    Status sync_markers(std::vector<pw_sync_marker>& out) const {
        return detail::list(out, [&](pw_sync_marker* p, size_t n, size_t* m) { return pw_feet_sync_markers(get(), p, n, m); });
    }
    /// The walk's root motion from walk time `from` to `to`.
    Result<pw_root_motion> root_motion(float from, float to) const {
        pw_root_motion m{};
        return detail::value(pw_feet_root_motion(get(), from, to, &m), m);
    }
    /// The pass in place on `rotations` (every bone) and `root`, in the
    /// buffers of `context` (the calling thread's, made for these feet);
    /// `states` (nullptr, or one per leg) says what it did.
    Status apply(FeetContext& context, float time, float weight, std::vector<pw_quat>& rotations, pw_vec3& root,
                 std::vector<pw_leg_state>* states = nullptr) const;
    /// As apply, after a layer of several poses: its weights.
    Status apply(FeetContext& context, float time, Span<float> weights, std::vector<pw_quat>& rotations,
                 pw_vec3& root, std::vector<pw_leg_state>* states = nullptr) const;
    /// As apply with weights, for a character whose `locks` (zeroed at first)
    /// you keep from frame to frame: a planted foot stays where it landed
    /// while the weights change.
    Status apply_held(FeetContext& context, pw_foot_locks& locks, float time, Span<float> weights,
                      std::vector<pw_quat>& rotations, pw_vec3& root,
                      std::vector<pw_leg_state>* states = nullptr) const;
    /// The pass for a crowd in one call: character c at times[c] with the
    /// weights weights[c * k ..][.. k] (k = weights.size() / times.size()),
    /// its rotations rotations[c * stride ..][.. bone count] and roots[c]
    /// corrected in place; `locks` (one per character, zeroed at first) for
    /// the held pass, nullptr for the stateless one; `states` (characters x
    /// legs) and `drops` (one per character) when given. Each character's
    /// output is its own call's, bit for bit; on failure nothing is written.
    /// `ground` (characters x legs, or empty: the walk's floor) is the
    /// engine's ground under each foot, as apply_ground takes one character's.
    Status apply_batch(FeetContext& context, Span<float> times, Span<float> weights,
                       std::vector<pw_foot_locks>* locks, std::vector<pw_quat>& rotations, size_t stride,
                       std::vector<pw_vec3>& roots, std::vector<pw_leg_state>* states = nullptr,
                       std::vector<float>* drops = nullptr, Span<pw_ground> ground = {}) const;
    /// As apply_batch on a part of the engine's own arrays (a thread's share
    /// of a crowd): `locks`, `roots` and `drops` (nullptr, or one per
    /// character) and `states` (state_count, characters x legs) as the C call
    /// takes them; `rotations` holds `rotation_count`.
    Status apply_batch(FeetContext& context, Span<float> times, Span<float> weights, pw_foot_locks* locks,
                       pw_quat* rotations, size_t rotation_count, size_t stride, pw_vec3* roots,
                       pw_leg_state* states = nullptr, size_t state_count = 0, float* drops = nullptr,
                       Span<pw_ground> ground = {}) const;
    /// Where to look the engine's ground up this frame: one point per leg
    /// (model space, on the walk's floor), `out` resized to the leg count.
    Status probe(FeetContext& context, float time, Span<float> weights, const std::vector<pw_quat>& rotations,
                 const pw_vec3& root, std::vector<pw_vec3>& out) const;
    /// As apply on the engine's ground: one pw_ground per leg, looked up where probe said.
    Status apply_ground(FeetContext& context, float time, Span<float> weights, Span<pw_ground> ground,
                        std::vector<pw_quat>& rotations, pw_vec3& root,
                        std::vector<pw_leg_state>* states = nullptr) const;
    /// As apply_ground for a character whose `locks` you keep from frame to
    /// frame (as apply_held): planted feet stay where they landed on the ground.
    Status apply_held_ground(FeetContext& context, pw_foot_locks& locks, float time, Span<float> weights,
                             Span<pw_ground> ground, std::vector<pw_quat>& rotations, pw_vec3& root,
                             std::vector<pw_leg_state>* states = nullptr) const;
    /// As apply_ground with the ground looked up inside the pass (one
    /// composition instead of two): `lookup(const pw_vec3* at, size_t count,
    /// pw_ground* out) noexcept` is called once with the probe's points.
    template <class F>
    Status apply_ground_lookup(FeetContext& context, float time, Span<float> weights, F& lookup,
                               std::vector<pw_quat>& rotations, pw_vec3& root,
                               std::vector<pw_leg_state>* states = nullptr) const;
    /// As apply_ground_lookup for a character whose `locks` you keep from
    /// frame to frame (as apply_held).
    template <class F>
    Status apply_held_ground_lookup(FeetContext& context, pw_foot_locks& locks, float time, Span<float> weights,
                                    F& lookup, std::vector<pw_quat>& rotations, pw_vec3& root,
                                    std::vector<pw_leg_state>* states = nullptr) const;
};

/// The buffers one feet pass works in (pw_feet_context): one per thread that
/// runs passes, never shared by two threads at once.
class FeetContext : public detail::Handle<pw_feet_context, pw_feet_context_free> {
public:
    using Handle::Handle;
    /// A context for passes of `feet` (or of feet with the same bone and leg counts).
    static Result<FeetContext> create(const Feet& feet) {
        pw_feet_context* c = nullptr;
        return detail::owned<FeetContext>(pw_feet_context_new(feet.get(), &c), c);
    }
    /// How far the last pass in this context lowered the root (the pelvis drop).
    Result<float> pelvis_drop() const {
        float d = 0;
        return detail::value(pw_feet_context_pelvis_drop(get(), &d), d);
    }
};

inline Status Feet::apply(FeetContext& context, float time, float weight, std::vector<pw_quat>& rotations,
                          pw_vec3& root, std::vector<pw_leg_state>* states) const {
    return Status::from(pw_feet_apply(get(), context.get(), time, weight, rotations.data(), rotations.size(), &root,
                                      states ? states->data() : nullptr, states ? states->size() : 0));
}

inline Status Feet::apply(FeetContext& context, float time, Span<float> weights, std::vector<pw_quat>& rotations,
                          pw_vec3& root, std::vector<pw_leg_state>* states) const {
    return Status::from(pw_feet_apply_weights(get(), context.get(), time, weights.data(), weights.size(),
                                              rotations.data(), rotations.size(), &root,
                                              states ? states->data() : nullptr, states ? states->size() : 0));
}

inline Status Feet::apply_held(FeetContext& context, pw_foot_locks& locks, float time, Span<float> weights,
                               std::vector<pw_quat>& rotations, pw_vec3& root,
                               std::vector<pw_leg_state>* states) const {
    return Status::from(pw_feet_apply_held(get(), context.get(), &locks, time, weights.data(), weights.size(),
                                           rotations.data(), rotations.size(), &root,
                                           states ? states->data() : nullptr, states ? states->size() : 0));
}

inline Status Feet::apply_batch(FeetContext& context, Span<float> times, Span<float> weights,
                                std::vector<pw_foot_locks>* locks, std::vector<pw_quat>& rotations, size_t stride,
                                std::vector<pw_vec3>& roots, std::vector<pw_leg_state>* states,
                                std::vector<float>* drops, Span<pw_ground> ground) const {
    // (the C call reads `times.size()` of each: a shorter vector is refused here)
    const size_t n = times.size();
    if (roots.size() != n || (locks && locks->size() != n) || (drops && drops->size() != n)) {
        return Status{PW_COUNT_MISMATCH, "apply_batch: roots, locks and drops take one per character"};
    }
    return Status::from(pw_feet_apply_batch(get(), context.get(), n, times.data(), weights.data(), weights.size(),
                                            locks ? locks->data() : nullptr, rotations.data(), rotations.size(),
                                            stride, roots.data(), states ? states->data() : nullptr,
                                            states ? states->size() : 0, drops ? drops->data() : nullptr,
                                            ground.empty() ? nullptr : ground.data(), ground.size()));
}

inline Status Feet::apply_batch(FeetContext& context, Span<float> times, Span<float> weights, pw_foot_locks* locks,
                                pw_quat* rotations, size_t rotation_count, size_t stride, pw_vec3* roots,
                                pw_leg_state* states, size_t state_count, float* drops,
                                Span<pw_ground> ground) const {
    return Status::from(pw_feet_apply_batch(get(), context.get(), times.size(), times.data(), weights.data(),
                                            weights.size(), locks, rotations, rotation_count, stride, roots, states,
                                            state_count, drops, ground.data(), ground.size()));
}

inline Status Feet::apply_held_ground(FeetContext& context, pw_foot_locks& locks, float time, Span<float> weights,
                                      Span<pw_ground> ground, std::vector<pw_quat>& rotations, pw_vec3& root,
                                      std::vector<pw_leg_state>* states) const {
    return Status::from(pw_feet_apply_held_ground(get(), context.get(), &locks, time, weights.data(), weights.size(),
                                                  ground.data(), ground.size(), rotations.data(), rotations.size(),
                                                  &root, states ? states->data() : nullptr,
                                                  states ? states->size() : 0));
}

inline Status Feet::probe(FeetContext& context, float time, Span<float> weights,
                          const std::vector<pw_quat>& rotations, const pw_vec3& root,
                          std::vector<pw_vec3>& out) const {
    out.resize(PW_MAX_LEGS);
    size_t n = 0;
    {
        std::vector<pw_leg> l;
        Status s = legs(l);
        if (!s.ok()) return s;
        n = l.size();
    }
    Status s = Status::from(pw_feet_probe(get(), context.get(), time, weights.data(), weights.size(),
                                          rotations.data(), rotations.size(), &root, out.data(), out.size()));
    out.resize(s.ok() ? n : 0);
    return s;
}

inline Status Feet::apply_ground(FeetContext& context, float time, Span<float> weights, Span<pw_ground> ground,
                                 std::vector<pw_quat>& rotations, pw_vec3& root,
                                 std::vector<pw_leg_state>* states) const {
    return Status::from(pw_feet_apply_ground(get(), context.get(), time, weights.data(), weights.size(),
                                             ground.data(), ground.size(), rotations.data(), rotations.size(), &root,
                                             states ? states->data() : nullptr, states ? states->size() : 0));
}

template <class F>
Status Feet::apply_ground_lookup(FeetContext& context, float time, Span<float> weights, F& lookup,
                                 std::vector<pw_quat>& rotations, pw_vec3& root,
                                 std::vector<pw_leg_state>* states) const {
    // it is called through C: an exception must not cross it
    static_assert(std::is_nothrow_invocable_v<F&, const pw_vec3*, size_t, pw_ground*>,
                  "the lookup must be callable as lookup(const pw_vec3*, size_t, pw_ground*) noexcept");
    pw_ground_lookup call = [](void* user, const pw_vec3* at, size_t count, pw_ground* out) {
        (*static_cast<F*>(user))(at, count, out);
    };
    return Status::from(pw_feet_apply_ground_lookup(get(), context.get(), time, weights.data(), weights.size(), call,
                                                    static_cast<void*>(&lookup), rotations.data(), rotations.size(),
                                                    &root, states ? states->data() : nullptr,
                                                    states ? states->size() : 0));
}

template <class F>
Status Feet::apply_held_ground_lookup(FeetContext& context, pw_foot_locks& locks, float time, Span<float> weights,
                                      F& lookup, std::vector<pw_quat>& rotations, pw_vec3& root,
                                      std::vector<pw_leg_state>* states) const {
    // it is called through C: an exception must not cross it
    static_assert(std::is_nothrow_invocable_v<F&, const pw_vec3*, size_t, pw_ground*>,
                  "the lookup must be callable as lookup(const pw_vec3*, size_t, pw_ground*) noexcept");
    pw_ground_lookup call = [](void* user, const pw_vec3* at, size_t count, pw_ground* out) {
        (*static_cast<F*>(user))(at, count, out);
    };
    return Status::from(pw_feet_apply_held_ground_lookup(get(), context.get(), &locks, time, weights.data(),
                                                         weights.size(), call, static_cast<void*>(&lookup),
                                                         rotations.data(), rotations.size(), &root,
                                                         states ? states->data() : nullptr,
                                                         states ? states->size() : 0));
}

/// One grid of the original's CSederberg on two signals the caller holds
/// (`down` the first, whose samples the result takes): m_vPathResult's
/// (time, value) points into `out`. `params` nullptr: the original's weights.
inline Status legacy_sederberg_grid(Span<pw_point> down, Span<pw_point> across, const pw_timewarp_params* params,
                                    std::vector<pw_point>& out) {
    return detail::list(out, [&](pw_point* p, size_t n, size_t* m) {
        return pw_legacy_sederberg_grid(down.data(), down.size(), across.data(), across.size(), params, p, n, m);
    });
}

/// One signal set time warped onto another (the original's CSederberg).
class TimeWarp : public detail::Handle<pw_timewarp, pw_timewarp_free> {
public:
    using Handle::Handle;
    /// `source` warped onto `target` with the arithmetic of `mode`
    /// (PW_MODE_LEGACY: the original's CSederberg); `params` nullptr: the original's.
    static Result<TimeWarp> create(const MorphData& target, const MorphData& source, pw_mode mode = PW_MODE_CLEAN,
                                   const pw_timewarp_params* params = nullptr) {
        pw_timewarp* t = nullptr;
        return detail::owned<TimeWarp>(pw_timewarp_new(target.get(), source.get(), params, mode, &t), t);
    }
    Status path(size_t bone, pw_channel channel, std::vector<pw_index_pair>& out) const {
        return detail::list(
            out, [&](pw_index_pair* p, size_t n, size_t* m) { return pw_timewarp_path(get(), bone, channel, p, n, m); });
    }
    /// The source's channel warped onto the target's samples.
    Status signal(size_t bone, pw_channel channel, std::vector<float>& out) const {
        return detail::list(
            out, [&](float* p, size_t n, size_t* m) { return pw_timewarp_signal(get(), bone, channel, p, n, m); });
    }
};

/// Locomotion cycles (a walk, a run) aligned once and blended per frame in
/// step by speed. Immutable: evaluate from any thread, each with its own GaitContext.
class Gait : public detail::Handle<pw_gait, pw_gait_free> {
public:
    using Handle::Handle;
    /// Two to PW_MAX_GAIT_CYCLES cycles on `skeleton`; kept slowest first.
    static Result<Gait> create(const Skeleton& skeleton, Span<const Clip*> cycles) {
        std::vector<const pw_clip*> raw;
        raw.reserve(cycles.size());
        for (const Clip* c : cycles) raw.push_back(c ? c->get() : nullptr);
        pw_gait* g = nullptr;
        return detail::owned<Gait>(pw_gait_new(skeleton.get(), raw.data(), raw.size(), &g), g);
    }
    /// The number of cycles (the length of every weights array).
    Result<size_t> cycle_count() const {
        size_t n = 0;
        return detail::value(pw_gait_info(get(), &n, nullptr, 0), n);
    }
    /// Each cycle's speed, slowest first.
    Status speeds(std::vector<float>& out) const {
        size_t n = 0;
        Status s = Status::from(pw_gait_info(get(), &n, nullptr, 0));
        if (!s) return s;
        out.resize(n);
        return Status::from(pw_gait_info(get(), nullptr, out.data(), out.size()));
    }
    /// The weights for `speed` (`weights` one per cycle); the blended cycle's
    /// duration into `duration` when not nullptr.
    Status weights_for_speed(float speed, float* weights, size_t count, float* duration = nullptr) const {
        return Status::from(pw_gait_weights_for_speed(get(), speed, weights, count, duration));
    }
    /// The speed these weights blend: what the character travels at with
    /// its planted feet still (stride warping covers another speed).
    Result<float> speed(Span<float> weights) const {
        float v = 0;
        return detail::value(pw_gait_speed(get(), weights.data(), weights.size(), &v), v);
    }
    /// The phase `dt` seconds after `phase` at these weights.
    Result<float> advance(float phase, float dt, Span<float> weights) const {
        float p = 0;
        return detail::value(pw_gait_advance(get(), phase, dt, weights.data(), weights.size(), &p), p);
    }
    /// The time in cycle `cycle`'s clip (0 the slowest) at the gait's phase:
    /// where a style layer built on that cycle is read to go on top in step.
    Result<float> cycle_time(size_t cycle, float phase) const {
        float t = 0;
        return detail::value(pw_gait_cycle_time(get(), cycle, phase, &t), t);
    }
    /// Leg `leg`'s contact weight at the gait's phase under these weights
    /// (1 planted, 0 swinging): what the feet pass after the blend plants by.
    Result<float> contact(size_t leg, float phase, Span<float> weights) const {
        float c = 0;
        return detail::value(pw_gait_contact(get(), leg, phase, weights.data(), weights.size(), &c), c);
    }
    /// Leg `leg`'s stance weight (1 from landing to lift-off, easing to 0 in
    /// the swing): what the frame call scales each leg's stride by.
    Result<float> stance(size_t leg, float phase, Span<float> weights) const {
        float c = 0;
        return detail::value(pw_gait_stance(get(), leg, phase, weights.data(), weights.size(), &c), c);
    }
};

/// The frame call's cadence and stride scale for a speed `ratio` times the
/// blend's own (each its square root, clamped to 0.25-4; 1 within 1e-4 of 1).
struct CadenceAndStride {
    float cadence = 1;
    float stride = 1;
};
inline CadenceAndStride cadence_and_stride(float ratio) {
    CadenceAndStride out;
    // (infallible with both out-pointers given)
    pw_gait_cadence_and_stride(ratio, &out.cadence, &out.stride);
    return out;
}

/// The buffers one gait evaluation works in (one per thread).
class GaitContext : public detail::Handle<pw_gait_context, pw_gait_context_free> {
public:
    using Handle::Handle;
    static Result<GaitContext> create(const Gait& gait) {
        pw_gait_context* c = nullptr;
        return detail::owned<GaitContext>(pw_gait_context_new(gait.get(), &c), c);
    }
    /// Every bone at the gait's `phase` into the caller's buffer (the
    /// per-frame call: no allocation).
    Status evaluate(const Gait& gait, float phase, Span<float> weights, pw_quat* out, size_t count) {
        return Status::from(pw_gait_evaluate(gait.get(), get(), phase, weights.data(), weights.size(), out, count));
    }
    /// Stride warping in place: the legs as if moving at `scale` (0.5 to 2)
    /// times their cycle's speed along `ahead`; `root` nullptr: the rest offset.
    Status stride_warp(const Gait& gait, pw_vec3 ahead, float scale, pw_quat* rotations, size_t count,
                       const pw_vec3* root = nullptr) {
        return Status::from(pw_gait_stride_warp(gait.get(), get(), ahead, scale, rotations, count, root));
    }
    /// As stride_warp, leg `l` by `scales[l]` (one per leg of the set): as
    /// the frame call warps, each leg by 1 + (scale - 1) x its stance.
    Status stride_warp_legs(const Gait& gait, pw_vec3 ahead, Span<float> scales, pw_quat* rotations, size_t count,
                            const pw_vec3* root = nullptr) {
        return Status::from(pw_gait_stride_warp_legs(gait.get(), get(), ahead, scales.data(), scales.size(),
                                                     rotations, count, root));
    }
    /// The feet pass after the blend, in place, for a character whose `locks`
    /// you keep (zeroed for a new one); `moved`: where the ground under the
    /// character goes by the next frame (minus the direction of travel x
    /// speed x dt).
    Status plant(const Gait& gait, float phase, Span<float> weights, pw_vec3 moved, pw_gait_locks& locks,
                 pw_quat* rotations, size_t count, pw_vec3& root) {
        return Status::from(pw_gait_plant(gait.get(), get(), phase, weights.data(), weights.size(), moved, &locks,
                                          rotations, count, &root));
    }
};

#if defined(POSEWARP_FEATURE_IO)
inline Status bvh::save_layer(const char* path, const Skeleton& skeleton, const Layer& layer, Span<float> weights,
                              const Feet* feet, const pw_sample_window& window) {
    return Status::from(pw_bvh_save_layer(path, skeleton.get(), layer.get(), weights.data(), weights.size(),
                                          feet ? feet->get() : nullptr, &window));
}
inline Status gltf::save_layer(const char* path, const Skeleton& skeleton, const Layer& layer, Span<float> weights,
                               const Feet* feet, const pw_sample_window& window) {
    return Status::from(pw_gltf_save_layer(path, skeleton.get(), layer.get(), weights.data(), weights.size(),
                                           feet ? feet->get() : nullptr, &window));
}
inline Status gltf::save_layer_into(const char* source, const char* path, const char* name,
                                    const Skeleton& skeleton, const Layer& layer, Span<float> weights,
                                    const Feet* feet, const pw_sample_window& window) {
    return Status::from(pw_gltf_save_layer_into(source, path, name, skeleton.get(), layer.get(), weights.data(),
                                                weights.size(), feet ? feet->get() : nullptr, &window));
}
#endif

}  // namespace posewarp

#endif  // POSEWARP_HPP
