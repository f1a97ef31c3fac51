// posewarp stick-man demo: the thesis's seven views of the warp (Example1),
// the walk + run jog and the live layer, each beside the walk it came from,
// with a timeline and a signal panel like figures 7.1 to 7.10.
//
//   posewarp_demo [--headless] [--frames N] [--out DIR] [--view V]
//                 [--walk FILE[#ANIM]] [--pose NAME|FILE@SECONDS|FILE#FRAME]
//                 [--overlay] [--no-feet] [--terrain flat|ramp|stairs] [--show-help]
//                 [--dump FILE] [--size WxH]
//
// Keys (H shows them): 1-7 the views, 8 the jog, 9 the live layer, O side by
// side or overlay, P next pose, B next low-pass band, G the band gains, [ ]
// the jog's weight, N/C the panel's bone and channel; in the live layer W/S
// the pose's weight, E/X the second pose's, M its upper-body mask, Q
// Euler/quaternion form, F the feet pass, T the ground under it (flat,
// ramp, stairs); space pause, left/right scrub, A/D
// or a mouse drag orbit, Esc quit. `--break framing|hud|ground` draws that
// part wrong on purpose (ground: the feet pass on the flat floor under the
// drawn terrain), for the checker's own test.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "font.hpp"
#include "scene.hpp"

namespace {

struct Options {
    bool headless = false;
    int frames = 24;
    std::string out = "demo_frames";
    int view = 0;  // 0: every view (headless) / 7 (interactive)
    std::string walk;  // empty: the built-in walk
    std::string pose = "crouch";
    std::string dump;
    std::string broken;  // tests only: "framing" or "hud" draws that part wrong on purpose
    bool feet = true, overlay = false, help = false;
    int terrain = 0;  // demo::Terrain
    int width = 1280, height = 720;
};

int usage(const char* msg) {
    std::fprintf(stderr,
                 "posewarp_demo: %s\nusage: posewarp_demo [--headless] [--frames N] [--out DIR] [--view 1-10] "
                 "[--walk FILE[#ANIM]] [--pose NAME|FILE@SECONDS|FILE#FRAME] [--overlay] [--no-feet] [--terrain flat|ramp|stairs] [--show-help] "
                 "[--dump FILE] [--size WxH]\n",
                 msg);
    return 2;
}

struct Vertex {
    float x, y, z, r, g, b;
};

const char* kVert = R"(#version 330 core
layout(location = 0) in vec3 p;
layout(location = 1) in vec3 c;
uniform mat4 mvp;
out vec3 col;
void main() { gl_Position = mvp * vec4(p, 1.0); col = c; })";
const char* kFrag = R"(#version 330 core
in vec3 col;
out vec4 o;
void main() { o = vec4(col, 1.0); })";

GLuint compile(GLenum type, const char* src) {
    GLuint s = glCreateShader(type);
    glShaderSource(s, 1, &src, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024];
        glGetShaderInfoLog(s, sizeof log, nullptr, log);
        std::fprintf(stderr, "posewarp_demo: shader: %s\n", log);
    }
    return s;
}

struct Renderer {
    GLuint prog = 0, vao = 0, vbo = 0;
    GLint mvp = -1;
    bool init() {
        prog = glCreateProgram();
        glAttachShader(prog, compile(GL_VERTEX_SHADER, kVert));
        glAttachShader(prog, compile(GL_FRAGMENT_SHADER, kFrag));
        glLinkProgram(prog);
        GLint ok = 0;
        glGetProgramiv(prog, GL_LINK_STATUS, &ok);
        if (!ok) return false;
        mvp = glGetUniformLocation(prog, "mvp");
        glGenVertexArrays(1, &vao);
        glGenBuffers(1, &vbo);
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
        glEnableVertexAttribArray(1);
        glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(3 * sizeof(float)));
        return true;
    }
    void draw(const std::vector<Vertex>& v, GLenum mode, const glm::mat4& m) {
        if (v.empty()) return;
        glUseProgram(prog);
        glUniformMatrix4fv(mvp, 1, GL_FALSE, glm::value_ptr(m));
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, vbo);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(v.size() * sizeof(Vertex)), v.data(), GL_STREAM_DRAW);
        glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
    }
};

struct App {
    Options opt;
    demo::Scene scene;
    Renderer gl;
    int view = 7, pose_index = 1;
    float t = 1.5f, orbit = 0.6f;
    bool paused = false, overlay = false, help = false;
    int panel_channel = 0;
    std::vector<pw_vec3> joints, walk_joints;  // the view's figure, and the walk beside it
    std::vector<float> text_boxes;             // x0 y0 x1 y1 of every text drawn this frame
    std::string error;
    glm::vec3 eye{0, 0, 0}, right{1, 0, 0};

    float H() const { return scene.height; }
    /// Where each figure stands: the walk to the left, the view to the right
    /// (both at the walk's place in overlay mode, the walk as a ghost).
    float spread() const { return overlay ? 0.0f : 0.42f * H(); }

    glm::mat4 camera(int w, int h) {
        glm::vec3 root = walk_joints.empty() ? glm::vec3(0, scene.ground + H() * 0.5f, 0)
                                             : glm::vec3(walk_joints[0].x, walk_joints[0].y, walk_joints[0].z);
        glm::vec3 target(root.x, scene.ground + 0.36f * H(), root.z);
        float dist = 2.5f * H() * (opt.broken == "framing" ? 0.2f : 1.0f);
        glm::vec3 dir(std::sin(orbit), 0.16f, std::cos(orbit));
        eye = target + glm::normalize(dir) * dist;
        right = glm::normalize(glm::vec3(std::cos(orbit), 0, -std::sin(orbit)));
        return glm::perspective(glm::radians(40.0f), float(w) / float(h), 0.01f * H(), 60.0f * H()) *
               glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    }

    /// A camera-facing quad from a to b, `width` wide.
    void segment(std::vector<Vertex>& out, glm::vec3 a, glm::vec3 b, float width, glm::vec3 c) const {
        glm::vec3 d = b - a, v = eye - 0.5f * (a + b);
        glm::vec3 side = glm::cross(d, v);
        if (glm::length(side) < 1e-9f) return;
        side = glm::normalize(side) * (0.5f * width);
        glm::vec3 p[4] = {a - side, a + side, b + side, b - side};
        for (int i : {0, 1, 2, 0, 2, 3}) out.push_back({p[i].x, p[i].y, p[i].z, c.r, c.g, c.b});
    }
    /// A flat quad on the ground from a to b (the shadow of a bone).
    void shadow(std::vector<Vertex>& out, glm::vec3 a, glm::vec3 b, float width, glm::vec3 c) const {
        float y = scene.ground + 0.002f * H();
        a.y = b.y = y;
        glm::vec3 d = b - a;
        glm::vec3 side = glm::length(d) < 1e-9f ? glm::vec3(0.5f * width, 0, 0)
                                                 : glm::normalize(glm::cross(d, glm::vec3(0, 1, 0))) * (0.5f * width);
        glm::vec3 p[4] = {a - side, a + side, b + side, b - side};
        for (int i : {0, 1, 2, 0, 2, 3}) out.push_back({p[i].x, p[i].y, p[i].z, c.r, c.g, c.b});
    }
    /// A camera-facing disc (a joint).
    void disc(std::vector<Vertex>& out, glm::vec3 p, float r, glm::vec3 c) const {
        glm::vec3 f = glm::normalize(eye - p), u = glm::normalize(glm::cross(f, right)), s = glm::cross(u, f);
        const int n = 10;
        for (int k = 0; k < n; ++k) {
            float a0 = 6.2831853f * float(k) / n, a1 = 6.2831853f * float(k + 1) / n;
            glm::vec3 q0 = p + r * (std::cos(a0) * s + std::sin(a0) * u), q1 = p + r * (std::cos(a1) * s + std::sin(a1) * u);
            out.push_back({p.x, p.y, p.z, c.r, c.g, c.b});
            out.push_back({q0.x, q0.y, q0.z, c.r, c.g, c.b});
            out.push_back({q1.x, q1.y, q1.z, c.r, c.g, c.b});
        }
    }
    /// A ring on the ground (a planted foot, a footprint).
    void ring(std::vector<Vertex>& out, glm::vec3 p, float r, glm::vec3 c) const {
        float y = scene.ground + 0.003f * H();
        const int n = 16;
        for (int k = 0; k < n; ++k) {
            float a0 = 6.2831853f * float(k) / n, a1 = 6.2831853f * float(k + 1) / n;
            glm::vec3 i0(p.x + 0.7f * r * std::cos(a0), y, p.z + 0.7f * r * std::sin(a0));
            glm::vec3 o0(p.x + r * std::cos(a0), y, p.z + r * std::sin(a0));
            glm::vec3 i1(p.x + 0.7f * r * std::cos(a1), y, p.z + 0.7f * r * std::sin(a1));
            glm::vec3 o1(p.x + r * std::cos(a1), y, p.z + r * std::sin(a1));
            for (const glm::vec3& q : {i0, o0, o1, i0, o1, i1}) out.push_back({q.x, q.y, q.z, c.r, c.g, c.b});
        }
    }

    /// The terrain as a strip of quads along the walk's way around the
    /// figure, heights relative to the ground its origin stands on.
    void terrain(std::vector<Vertex>& out, glm::vec3 offset) const {
        const pw_vec3 f = scene.forward, v = scene.root_velocity;
        glm::vec3 fwd(f.x, 0, f.z), side(-f.z, 0, f.x);
        float a0 = scene.along(joints[0], t), base = scene.origin_height(a0);
        float step = 0.3f * H() / 1.8f / 6.0f, half = 0.3f * H();  // a sixth of a tread
        auto at = [&](float a, float s) {
            glm::vec3 world = fwd * a + side * s;  // (the world's origin; the model is the world less v t)
            return glm::vec3(world.x - v.x * t, scene.ground + scene.terrain_height(a) - base, world.z - v.z * t) +
                   offset;
        };
        // lateral offset of the figure's root, so the strip runs under it
        float s0 = (joints[0].x + v.x * t) * side.x + (joints[0].z + v.z * t) * side.z;
        for (float a = a0 - 1.0f * H(); a < a0 + 1.0f * H(); a += step) {
            glm::vec3 p[4] = {at(a, s0 - half), at(a, s0 + half), at(a + step, s0 + half), at(a + step, s0 - half)};
            float rise = std::fabs(p[2].y - p[1].y) / step;
            float c = rise > 1.0f ? 0.62f : 0.8f - 0.1f * rise;  // risers darker than treads
            for (int i : {0, 1, 2, 0, 2, 3}) out.push_back({p[i].x, p[i].y, p[i].z, c, 0.93f * c, 0.8f * c});
        }
    }

    void figure(std::vector<Vertex>& tris, std::vector<Vertex>& shadows, const std::vector<pw_vec3>& js,
                glm::vec3 offset, bool ghost) const {
        float w = (ghost ? 0.018f : 0.03f) * H(), jr = (ghost ? 0.014f : 0.022f) * H();
        for (size_t b = 0; b < js.size(); ++b) {
            int p = scene.skeleton.parent(b).value();
            glm::vec3 pb = glm::vec3(js[b].x, js[b].y, js[b].z) + offset;
            glm::vec3 c = ghost ? glm::vec3(0.62f, 0.64f, 0.68f)
                          : demo::left_side(scene.skeleton.name(b).value()) ? glm::vec3(0.85f, 0.3f, 0.22f)
                                                                            : glm::vec3(0.18f, 0.38f, 0.8f);
            if (p >= 0) {
                glm::vec3 pp = glm::vec3(js[size_t(p)].x, js[size_t(p)].y, js[size_t(p)].z) + offset;
                if (glm::length(pb - pp) > 1e-6f * H()) {
                    segment(tris, pp, pb, w, c);
                    if (!ghost) shadow(shadows, pp, pb, 1.3f * w, glm::vec3(0.72f, 0.73f, 0.75f));
                }
            }
            disc(tris, pb, jr, ghost ? c : glm::vec3(0.15f, 0.15f, 0.17f));
        }
    }

    /// Draws one frame at the current time; fills `joints` and `walk_joints`.
    bool frame(int w, int h) {
        text_boxes.clear();
        auto s = scene.joints(view, t, joints);
        auto sw = scene.joints(demo::WALK, t, walk_joints);
        if (!s || !sw) {
            error = s ? sw.message : s.message;
            return false;
        }
        glViewport(0, 0, w, h);
        glClearColor(0.95f, 0.96f, 0.97f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glm::mat4 vp = camera(w, h);
        glm::vec3 off_walk = -spread() * right, off_view = spread() * right;
        // the ground: a grid around the figures, fixed in the world
        std::vector<Vertex> tris, shadows, lines;
        float step = H() / 4.0f, g = scene.ground;
        glm::vec3 c0(walk_joints[0].x, 0, walk_joints[0].z);
        float cx = std::round(c0.x / step) * step, cz = std::round(c0.z / step) * step;
        for (int k = -14; k <= 14; ++k) {
            float c = k % 4 == 0 ? 0.7f : 0.82f;
            lines.push_back({cx + float(k) * step, g, cz - 14 * step, c, c, c});
            lines.push_back({cx + float(k) * step, g, cz + 14 * step, c, c, c});
            lines.push_back({cx - 14 * step, g, cz + float(k) * step, c, c, c});
            lines.push_back({cx + 14 * step, g, cz + float(k) * step, c, c, c});
        }
        gl.draw(lines, GL_LINES, vp);
        // the engine's ground under the live layer's figure (T), fixed in the world
        if (view == demo::LIVE && scene.terrain != demo::FLAT && !joints.empty()) terrain(tris, off_view);
        // planted feet (the walk's contacts) and, in the live layer, the
        // footprints of the contacts around now (moving with the world under an in-place walk)
        if (scene.has_feet) {
            for (size_t l = 0; l < scene.legs.size(); ++l) {
                size_t a = scene.legs[l].ankle;
                if (a >= joints.size()) continue;
                bool planted = scene.planted(l, t);
                glm::vec3 foot = glm::vec3(joints[a].x, joints[a].y, joints[a].z) + off_view;
                ring(shadows, foot, (planted ? 0.07f : 0.04f) * H(),
                     planted ? glm::vec3(0.15f, 0.65f, 0.25f) : glm::vec3(0.7f, 0.7f, 0.72f));
                if (view != demo::LIVE) continue;
                for (const pw_contact& c : scene.contacts[l]) {
                    glm::vec3 v(scene.root_velocity.x, 0, scene.root_velocity.z);
                    float d = scene.walk.duration().value();
                    for (int cycle = -1; cycle <= 1; ++cycle) {
                        float start = c.start + float(cycle) * d + std::floor(t / d) * d;
                        if (start > t + 1.0f || start < t - 1.5f) continue;
                        glm::vec3 p = glm::vec3(c.lock.x, 0, c.lock.z) + v * (start - c.start) - v * t + off_view;
                        if (glm::length(v) == 0.0f) p = glm::vec3(c.lock.x, 0, c.lock.z) + off_view;
                        ring(shadows, p, 0.05f * H(), glm::vec3(0.45f, 0.5f, 0.55f));
                    }
                }
            }
        }
        figure(tris, shadows, walk_joints, off_walk, overlay);
        figure(tris, shadows, joints, off_view, false);
        glDepthMask(GL_FALSE);
        gl.draw(shadows, GL_TRIANGLES, vp);
        glDepthMask(GL_TRUE);
        gl.draw(tris, GL_TRIANGLES, vp);
        glDisable(GL_DEPTH_TEST);
        timeline(w, h);
        panel(w, h);
        hud(w, h);
        if (help) help_overlay(w, h);
        glEnable(GL_DEPTH_TEST);
        return true;
    }

    void text(std::vector<Vertex>& out, const std::string& s, float x, float y, float px, float g) {
        font::text(out, s.c_str(), x, y, px, g, g, g);
        text_boxes.insert(text_boxes.end(), {x, y, x + 6 * px * float(s.size()), y + 7 * px});
    }

    /// The timeline strip: the warp's weight over the span (the schedule, or
    /// the engine's weight in the live layer), each leg's contacts, and now.
    void timeline(int w, int h) {
        (void)h;
        glm::mat4 ortho = glm::ortho(0.0f, float(w), 0.0f, float(h));
        auto [t0, t1] = span();
        float x0 = 16, y0 = 18, tw = w * 0.5f, th = 60;
        auto X = [&](float tt) { return x0 + (tt - t0) / (t1 - t0) * tw; };
        std::vector<Vertex> v, q, txt;
        for (float y : {y0, y0 + th}) {
            v.push_back({x0, y, 0, 0.6f, 0.6f, 0.6f});
            v.push_back({x0 + tw, y, 0, 0.6f, 0.6f, 0.6f});
        }
        const int N = 120;
        for (int k = 1; k <= N; ++k) {
            float a = t0 + (t1 - t0) * float(k - 1) / N, b = t0 + (t1 - t0) * float(k) / N;
            auto wt = [&](float tt) {
                if (view == demo::LIVE) return std::clamp(scene.live_weights[0], 0.0f, 1.5f);
                auto r = scene.warp.weight(tt);
                return r ? r.value() : 0.0f;
            };
            float ya = y0 + 28 + 28 * wt(a), yb = y0 + 28 + 28 * wt(b);
            v.push_back({X(a), ya, 0, 0.85f, 0.4f, 0.1f});
            v.push_back({X(b), yb, 0, 0.85f, 0.4f, 0.1f});
            for (size_t l = 0; l < scene.contacts.size() && l < 2; ++l)
                if (scene.planted(l, a)) {
                    float yl = y0 + 4 + 12 * float(l);
                    for (auto p : {std::make_pair(X(a), yl), std::make_pair(X(b), yl), std::make_pair(X(b), yl + 9),
                                   std::make_pair(X(a), yl), std::make_pair(X(b), yl + 9), std::make_pair(X(a), yl + 9)})
                        q.push_back({p.first, p.second, 0, 0.15f, 0.65f, 0.25f});
                }
        }
        v.push_back({X(t), y0, 0, 0, 0, 0});
        v.push_back({X(t), y0 + th, 0, 0, 0, 0});
        gl.draw(q, GL_TRIANGLES, ortho);
        gl.draw(v, GL_LINES, ortho);
        text(txt, view == demo::LIVE ? "weight (engine)  contacts L R" : "warp weight (schedule)  contacts L R", x0,
             y0 + th + 5, 1.5f, 0.25f);
        gl.draw(txt, GL_TRIANGLES, ortho);
    }

    /// The signal panel: a bone's channel in the walk, the warp, the blend and the pose's level.
    void panel(int w, int h) {
        glm::mat4 ortho = glm::ortho(0.0f, float(w), 0.0f, float(h));
        float pw = w * 0.34f, ph = h * 0.15f, x0 = w - pw - 16, y0 = 18.0f;
        std::vector<Vertex> v;
        auto box = [&](float a, float b, float c, float d, float g) {
            v.push_back({a, b, 0, g, g, g}); v.push_back({c, b, 0, g, g, g});
            v.push_back({c, b, 0, g, g, g}); v.push_back({c, d, 0, g, g, g});
            v.push_back({c, d, 0, g, g, g}); v.push_back({a, d, 0, g, g, g});
            v.push_back({a, d, 0, g, g, g}); v.push_back({a, b, 0, g, g, g});
        };
        box(x0, y0, x0 + pw, y0 + ph, 0.6f);
        auto src = scene.warp.morph_data(PW_MORPH_SOURCE), res = scene.warp.morph_data(PW_MORPH_RESULT);
        std::vector<float> walk, warped, times;
        const size_t bone = scene.panel_bone;
        const pw_channel ch = static_cast<pw_channel>(panel_channel);
        if (src && res && src.value().signal(bone, ch, walk).ok() && res.value().signal(bone, ch, warped).ok() &&
            src.value().sample_times(times).ok() && !times.empty()) {
            float lo = 1e9f, hi = -1e9f;
            for (float a : walk) { lo = std::min(lo, a); hi = std::max(hi, a); }
            for (float a : warped) { lo = std::min(lo, a); hi = std::max(hi, a); }
            pw_euler pe{};
            pw_warping_pose_euler(scene.warp.get(), bone, &pe);
            const float pv = ch == PW_CHANNEL_PITCH ? pe.pitch : ch == PW_CHANNEL_HEADING ? pe.heading : pe.bank;
            lo = std::min(lo, pv) - 0.05f;
            hi = std::max(hi, pv) + 0.05f;
            const float t0 = times.front() - 0.5f, t1 = times.back() + 0.5f;
            auto X = [&](float tt) { return x0 + (tt - t0) / (t1 - t0) * pw; };
            auto Y = [&](float a) { return y0 + (a - lo) / (hi - lo) * ph; };
            auto strip = [&](const std::vector<float>& s, float r, float g, float b) {
                for (size_t k = 1; k < s.size(); ++k) {
                    v.push_back({X(times[k - 1]), Y(s[k - 1]), 0, r, g, b});
                    v.push_back({X(times[k]), Y(s[k]), 0, r, g, b});
                }
            };
            strip(walk, 0.2f, 0.3f, 0.9f);
            strip(warped, 0.9f, 0.4f, 0.1f);
            std::vector<float> blend(walk.size());
            for (size_t k = 0; k < walk.size(); ++k) {
                float wt = scene.warp.weight(times[k]).value();
                blend[k] = walk[k] + wt * (warped[k] - walk[k]);  // weight-blended, for the plot
            }
            strip(blend, 0.1f, 0.6f, 0.2f);
            v.push_back({X(t0), Y(pv), 0, 0.6f, 0.1f, 0.6f});
            v.push_back({X(t1), Y(pv), 0, 0.6f, 0.1f, 0.6f});
            float tc = std::clamp(t, t0, t1);
            v.push_back({X(tc), y0, 0, 0, 0, 0});
            v.push_back({X(tc), y0 + ph, 0, 0, 0, 0});
        }
        gl.draw(v, GL_LINES, ortho);
        std::vector<Vertex> txt;
        static const char* chn[] = {"pitch", "heading", "bank"};
        std::string label = scene.skeleton.name(bone).value() + " " + chn[panel_channel] + ": walk warp blend pose";
        float px = 1.5f;
        while (px > 1.0f && 6 * px * float(label.size()) > pw) px -= 0.25f;
        if (6 * px * float(label.size()) > pw) label = label.substr(0, size_t(pw / (6 * px)));
        text(txt, label, x0, y0 + ph + 5, px, 0.25f);
        gl.draw(txt, GL_TRIANGLES, ortho);
    }

    std::string live_hud() const {
        char b[200];
        std::snprintf(b, sizeof b, "%s %.1f, %s %.1f%s | %s", scene.pose_name.c_str(), scene.live_weights[0],
                      scene.second_name.c_str(), scene.live_weights[1], scene.upper_body ? " upper body" : "",
                      scene.quaternion_form ? "quaternion" : "Euler");
        std::string s = b;
        if (scene.has_feet) s += scene.feet_on ? " | feet on" : " | feet off";
        if (scene.has_feet) s += std::string(" | ground: ") + demo::terrain_name(scene.terrain);
        return s;
    }

    std::string gait_hud() const {
        if (!scene.has_gait) return "the gait needs a run: built-in walk only";
        demo::Scene::GaitFrame g;
        std::vector<pw_quat> rot(scene.skeleton.bone_count().value());
        pw_vec3 root{};
        if (!scene.gait_motion(t, rot, root, &g).ok()) return "gait: " + posewarp::last_error();
        char b[200];
        std::snprintf(b, sizeof b, "speed %.2f (Up/Down) | walk %.2f run %.2f | stride x%.2f | %s %.1f, %s %.1f on top%s",
                      g.speed, g.weights[0], g.weights[1], g.scale, scene.pose_name.c_str(), scene.live_weights[0],
                      scene.second_name.c_str(), scene.live_weights[1],
                      scene.has_feet ? (scene.feet_on ? " | feet on" : " | feet off") : "");
        return b;
    }

    /// Words of `s` in lines of at most `cols` characters (a word longer than a line is cut).
    static std::vector<std::string> wrap(const std::string& s, size_t cols) {
        std::vector<std::string> out;
        std::string line, word;
        auto flush_word = [&]() {
            while (word.size() > cols) {
                if (!line.empty()) out.push_back(line), line.clear();
                out.push_back(word.substr(0, cols));
                word.erase(0, cols);
            }
            if (word.empty()) return;
            if (!line.empty() && line.size() + 1 + word.size() > cols) out.push_back(line), line.clear();
            line += (line.empty() ? "" : " ") + word;
            word.clear();
        };
        for (char c : s) {
            if (c == ' ') flush_word();
            else word += c;
        }
        flush_word();
        if (!line.empty()) out.push_back(line);
        return out;
    }

    void hud(int w, int h) {
        char head[256], weight[48] = "";
        if (view != demo::LIVE && view != demo::GAIT)  // the live layer's and gait's weights are the engine's (the next line)
            std::snprintf(weight, sizeof weight, " | warp weight %.2f", scene.warp.weight(t).value());
        std::snprintf(head, sizeof head, "%d %s | walk %s | pose %s | t %.2f s%s", view, demo::view_name(view),
                      scene.walk_name.c_str(), scene.pose_name.c_str(), t, weight);
        std::string extra = view == demo::LOW_PASS ? "band " + std::to_string(scene.band)
                            : view == demo::JOG    ? (scene.builtin ? "jog weight " + std::to_string(scene.jog_weight).substr(0, 4)
                                                                    : std::string("the jog needs a run: built-in walk only"))
                            : view == demo::LIVE   ? live_hud()
                            : view == demo::GAIT   ? gait_hud()
                                                   : "";
        std::string side = overlay ? "walk as a ghost, the view over it (O: side by side)"
                                   : "left: the walk | right: the view (O: overlay) | H: help";
        float px = w >= 1000 ? 2.0f : 1.5f;
        float x = opt.broken == "hud" ? float(w) - 40.0f : 10.0f;
        size_t cols = size_t(std::max(8.0f, (float(w) - 20.0f) / (6 * px)));
        std::vector<std::string> lines;
        for (const std::string& s : {std::string(head), extra, side})
            for (const std::string& l : wrap(s, cols)) lines.push_back(l);
        std::vector<Vertex> txt;
        float y = float(h) - 10.0f - 7 * px;
        for (const std::string& l : lines) {
            if (y < 0) break;
            text(txt, l, x, y, px, l == lines[0] ? 0.08f : 0.3f);
            y -= 10 * px;
        }
        gl.draw(txt, GL_TRIANGLES, glm::ortho(0.0f, float(w), 0.0f, float(h)));
    }

    void help_overlay(int w, int h) {
        static const char* keys[] = {
            "1-7  the thesis's views   8  the jog   9  the live layer",
            "0  the gait by speed   up/down  its speed (F its feet pass)",
            "O  side by side / overlay   H  this help   Esc  quit",
            "space  pause   left/right  scrub   A/D or drag  orbit",
            "P  next pose (built-in)   B  low-pass band   G  band gains",
            "[ ]  the jog's weight   N/C  the panel's bone / channel",
            "live layer: W/S  pose weight   E/X  second pose's weight",
            "M  upper-body mask   Q  Euler / quaternion   F  feet pass",
            "T  the ground: flat / ramp / stairs (with the feet pass)",
        };
        glm::mat4 ortho = glm::ortho(0.0f, float(w), 0.0f, float(h));
        float px = w >= 1000 ? 2.0f : 1.25f, lh = 11 * px;
        float bw = std::min(float(w) - 20, 6 * px * 60 + 20), bh = lh * float(sizeof keys / sizeof keys[0]) + 20;
        float x0 = (float(w) - bw) / 2, y0 = (float(h) - bh) / 2;
        std::vector<Vertex> bg;
        for (auto p : {std::make_pair(x0, y0), std::make_pair(x0 + bw, y0), std::make_pair(x0 + bw, y0 + bh),
                       std::make_pair(x0, y0), std::make_pair(x0 + bw, y0 + bh), std::make_pair(x0, y0 + bh)})
            bg.push_back({p.first, p.second, 0, 1.0f, 1.0f, 0.97f});
        gl.draw(bg, GL_TRIANGLES, ortho);
        std::vector<Vertex> txt;
        size_t cols = size_t((bw - 20) / (6 * px));
        float y = y0 + bh - 10 - 7 * px;
        for (const char* k : keys) {
            std::string s = k;
            text(txt, s.size() > cols ? s.substr(0, cols) : s, x0 + 10, y, px, 0.1f);
            y -= lh;
        }
        gl.draw(txt, GL_TRIANGLES, ortho);
    }

    /// The times the demo plays: the warp's window, half a second either side.
    std::pair<float, float> span() const {
        auto c = scene.warp.config();
        if (!c) return {1.5f, 6.5f};
        return {std::max(0.0f, c.value().window.start - 0.5f), c.value().window.end + 0.5f};
    }
};

bool make_dir(const std::string& d) {
    if (mkdir(d.c_str(), 0755) == 0 || errno == EEXIST) {
        struct stat st;
        return stat(d.c_str(), &st) == 0 && S_ISDIR(st.st_mode) && access(d.c_str(), W_OK) == 0;
    }
    return false;
}

App* g_app = nullptr;

void on_key(GLFWwindow* win, int key, int, int action, int) {
    if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
    App& a = *g_app;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) a.view = key - GLFW_KEY_0;
    if (key == GLFW_KEY_0) a.view = demo::GAIT;
    if ((key == GLFW_KEY_UP || key == GLFW_KEY_DOWN) && a.scene.has_gait) {
        // the speed from now on (what came before stays as it was)
        auto& k = a.scene.gait_speeds;
        float v = std::clamp(a.scene.gait_speed_at(a.t) + (key == GLFW_KEY_UP ? 0.25f : -0.25f), 0.0f,
                             2.0f * a.scene.gait_run_speed);
        while (!k.empty() && k.back().first >= a.t) k.pop_back();
        k.push_back({a.t, v});
    }
    // the live layer: the weights (any value: past 1 exaggerates, below 0 inverts)
    if (key == GLFW_KEY_W || key == GLFW_KEY_S) a.scene.live_weights[0] += key == GLFW_KEY_W ? 0.1f : -0.1f;
    if (key == GLFW_KEY_E || key == GLFW_KEY_X) a.scene.live_weights[1] += key == GLFW_KEY_E ? 0.1f : -0.1f;
    if (key == GLFW_KEY_M) a.scene.upper_body = !a.scene.upper_body;
    if (key == GLFW_KEY_Q) a.scene.quaternion_form = !a.scene.quaternion_form;
    if (key == GLFW_KEY_F) a.scene.feet_on = !a.scene.feet_on;
    if (key == GLFW_KEY_T) a.scene.terrain = (a.scene.terrain + 1) % demo::TERRAINS;
    if (key == GLFW_KEY_P && a.scene.builtin) {
        a.pose_index = (a.pose_index + 1) % 5;
        a.error = a.scene.build(a.opt.walk, demo::pose_names[a.pose_index]);
    }
    if (key == GLFW_KEY_O) a.overlay = !a.overlay;
    if (key == GLFW_KEY_H) a.help = !a.help;
    if (key == GLFW_KEY_B) a.scene.band = (a.scene.band + 1) % 5;
    if (key == GLFW_KEY_G) {
        a.scene.gains_on = !a.scene.gains_on;
    }
    if (key == GLFW_KEY_LEFT_BRACKET || key == GLFW_KEY_RIGHT_BRACKET) {
        a.scene.jog_weight = std::clamp(a.scene.jog_weight + (key == GLFW_KEY_LEFT_BRACKET ? -0.1f : 0.1f), 0.0f, 1.0f);
        a.error = a.scene.rebuild_jog();
    }
    if (key == GLFW_KEY_N) a.scene.panel_bone = (a.scene.panel_bone + 1) % a.scene.skeleton.bone_count().value();
    if (key == GLFW_KEY_C) a.panel_channel = (a.panel_channel + 1) % 3;
    if (key == GLFW_KEY_SPACE) a.paused = !a.paused;
    if (key == GLFW_KEY_RIGHT) a.t += 0.05f;
    if (key == GLFW_KEY_LEFT) a.t = std::max(0.0f, a.t - 0.05f);
    if (key == GLFW_KEY_A) a.orbit -= 0.1f;
    if (key == GLFW_KEY_D) a.orbit += 0.1f;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(win, 1);
}

double g_drag_x = -1.0;

// Dragging with the left button orbits the camera about the stick-man.
void on_cursor(GLFWwindow* win, double x, double) {
    if (glfwGetMouseButton(win, GLFW_MOUSE_BUTTON_LEFT) != GLFW_PRESS) {
        g_drag_x = -1.0;
        return;
    }
    if (g_drag_x >= 0.0) g_app->orbit += float(x - g_drag_x) * 0.01f;
    g_drag_x = x;
}

}  // namespace

namespace {

/// Reads the command line into `o`; returns -1 to go on, or the exit code.
int parse_options(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&](const char* what) -> const char* {
            if (i + 1 >= argc) {
                usage((std::string(what) + " needs a value").c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        if (a == "--headless") o.headless = true;
        else if (a == "--frames") o.frames = std::atoi(next("--frames"));
        else if (a == "--out") o.out = next("--out");
        else if (a == "--view") o.view = std::atoi(next("--view"));
        else if (a == "--pose") o.pose = next("--pose");
        else if (a == "--walk") o.walk = next("--walk");
        else if (a == "--overlay") o.overlay = true;
        else if (a == "--show-help") o.help = true;
        else if (a == "--no-feet") o.feet = false;
        else if (a == "--terrain") {
            std::string v = next("--terrain");
            o.terrain = -1;
            for (int k = 0; k < demo::TERRAINS; ++k)
                if (v == demo::terrain_name(k)) o.terrain = k;
            if (o.terrain < 0) return usage("--terrain takes flat, ramp or stairs");
        }
        else if (a == "--break") o.broken = next("--break");
        else if (a == "--dump") o.dump = next("--dump");
        else if (a == "--size") {
            if (std::sscanf(next("--size"), "%dx%d", &o.width, &o.height) != 2) return usage("--size takes WxH");
        } else if (a == "--help" || a == "-h") {
            usage("help");
            return 0;
        } else return usage(("unknown option " + a).c_str());
    }
    if (o.frames < 1 || o.frames > 10000) return usage("--frames takes 1 to 10000");
    if (o.view < 0 || o.view > demo::VIEWS) return usage("--view takes 1 to 10");
    if (o.width < 64 || o.height < 64 || o.width > 4096 || o.height > 4096) return usage("--size out of range");
    if (!o.broken.empty() && o.broken != "framing" && o.broken != "hud" && o.broken != "ground" && o.broken != "gait")
        return usage("--break takes framing, hud, ground or gait");
    return -1;
}

/// A window with an OpenGL 3.3 core context (hidden when headless), or nullptr
/// after saying why; glfwInit has run when it returns non-null.
GLFWwindow* open_window(const Options& o) {
    if (!glfwInit()) {
        std::fprintf(stderr, "posewarp_demo: no display or OpenGL (glfwInit failed); run under xvfb-run\n");
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    if (o.headless) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* win = glfwCreateWindow(o.width, o.height, "posewarp", nullptr, nullptr);
    if (!win) {
        std::fprintf(stderr, "posewarp_demo: no OpenGL 3.3 core context could be made\n");
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(win);
    glfwSetKeyCallback(win, on_key);
    glfwSetCursorPosCallback(win, on_cursor);
    return win;
}

/// Writes what the frame just drawn shows to `dump`: a row per joint of the
/// view's figure (model space and where it was drawn on screen), "walk" rows
/// for the walk beside it, "text" rows for every text box, "foot" rows for
/// each leg (planted in the walk, the ankle's height in both figures), and a
/// "frame" row (the figure's height, the ground, whether the feet pass ran).
void dump_joints(App& app, int fw, int fh, int f, std::ofstream& dump) {
    glm::mat4 vp = app.camera(fw, fh);
    char row[256];
    auto screen = [&](const pw_vec3& p, glm::vec3 off, float& sx, float& sy) {
        glm::vec4 c = vp * glm::vec4(p.x + off.x, p.y + off.y, p.z + off.z, 1.0f);
        sx = (c.x / c.w * 0.5f + 0.5f) * float(fw);
        sy = (c.y / c.w * 0.5f + 0.5f) * float(fh);
    };
    glm::vec3 off_view = app.spread() * app.right, off_walk = -off_view;
    for (size_t j = 0; j < app.joints.size(); ++j) {
        float sx, sy;
        screen(app.joints[j], off_view, sx, sy);
        std::snprintf(row, sizeof row, "%d %d %.6f %zu %.7g %.7g %.7g %.2f %.2f\n", app.view, f, app.t, j,
                      app.joints[j].x, app.joints[j].y, app.joints[j].z, sx, sy);
        dump << row;
    }
    for (size_t j = 0; j < app.walk_joints.size(); ++j) {
        float sx, sy;
        screen(app.walk_joints[j], off_walk, sx, sy);
        std::snprintf(row, sizeof row, "walk %d %d %zu %.2f %.2f\n", app.view, f, j, sx, sy);
        dump << row;
    }
    for (size_t k = 0; k + 3 < app.text_boxes.size(); k += 4) {
        std::snprintf(row, sizeof row, "text %d %d %.1f %.1f %.1f %.1f\n", app.view, f, app.text_boxes[k],
                      app.text_boxes[k + 1], app.text_boxes[k + 2], app.text_boxes[k + 3]);
        dump << row;
    }
    const demo::Scene& s = app.scene;
    for (size_t l = 0; l < s.legs.size(); ++l) {
        size_t a = s.legs[l].ankle;
        if (a >= app.joints.size() || a >= app.walk_joints.size()) continue;
        // the ground the feet pass stood this ankle on (0 off the live layer or on flat ground)
        float g = 0.0f;
        if (app.view == demo::LIVE && s.terrain != demo::FLAT) {
            auto p = s.walk.position(0, app.t);
            if (p) g = s.ground_under(app.joints[a], app.t, p.value()).height;
        }
        std::snprintf(row, sizeof row, "foot %d %d %zu %d %.6g %.6g %.6g\n", app.view, f, l,
                      s.planted(l, app.t) ? 1 : 0, app.joints[a].y, app.walk_joints[a].y, g);
        dump << row;
    }
    std::snprintf(row, sizeof row, "frame %d %d %.6g %.6g %d %d %d %d\n", app.view, f, s.height, s.ground,
                  s.has_feet && s.feet_on ? 1 : 0, fw, fh, s.terrain);
    dump << row;
}

/// Headless: every view (or `--view`), `--frames` frames each over the time
/// span, as PNG files and one contact sheet. Returns the exit code.
int capture(App& app, GLFWwindow* win, std::ofstream& dump) {
    const Options& o = app.opt;
    // Hundreds of frames a run: stb's default deflate level (8) spent four
    // fifths of the headless run compressing. Level 2 writes the same pixels
    // in larger files, faster.
    stbi_write_png_compression_level = 2;
    stbi_write_force_png_filter = 1;  // "sub": no search over the five filters per line
    std::vector<int> views;
    if (o.view) views.push_back(o.view);
    else for (int v = 1; v <= demo::VIEWS; ++v) views.push_back(v);
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    std::vector<unsigned char> px(size_t(fw) * fh * 4), flip(px.size());
    // contact sheet: every view's frames at a quarter size, one row per view
    int tw = fw / 4, th = fh / 4, cols = std::min(o.frames, 8);
    std::vector<unsigned char> sheet(size_t(tw) * cols * th * views.size() * 3, 255);
    auto [t0, t1] = app.span();
    for (size_t vi = 0; vi < views.size(); ++vi) {
        app.view = views[vi];
        for (int f = 0; f < o.frames; ++f) {
            app.t = t0 + (t1 - t0) * float(f) / float(std::max(1, o.frames - 1));
            if (!app.frame(fw, fh)) {
                std::fprintf(stderr, "posewarp_demo: %s\n", app.error.c_str());
                return 1;
            }
            glFinish();
            glReadPixels(0, 0, fw, fh, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
            for (int y = 0; y < fh; ++y)
                std::memcpy(&flip[size_t(y) * fw * 4], &px[size_t(fh - 1 - y) * fw * 4], size_t(fw) * 4);
            char name[512];
            std::snprintf(name, sizeof name, "%s/view%d_frame%03d.png", o.out.c_str(), app.view, f);
            if (!stbi_write_png(name, fw, fh, 4, flip.data(), fw * 4)) {
                std::fprintf(stderr, "posewarp_demo: cannot write %s\n", name);
                return 1;
            }
            if (f < cols)
                for (int y = 0; y < th; ++y)
                    for (int x = 0; x < tw; ++x)
                        for (int c = 0; c < 3; ++c)
                            sheet[((vi * th + y) * size_t(tw) * cols + size_t(f) * tw + x) * 3 + c] =
                                flip[(size_t(y) * 4 * fw + size_t(x) * 4) * 4 + c];
            if (dump) dump_joints(app, fw, fh, f, dump);
        }
    }
    // the live layer's ankles in the world at 60 fps over the span, and the
    // walk's own, for the checker's foot-skate measurement (an in-place
    // walk's world moves under it at the root speed; a planted foot rolls,
    // its ankle moving with the heel, and the pass's goes where the walk's goes)
    if (dump && std::find(views.begin(), views.end(), int(demo::LIVE)) != views.end()) {
        std::vector<pw_vec3> js, ws;
        const pw_vec3 v = app.scene.root_velocity;
        for (float tt = t0; tt <= t1; tt += 1.0f / 60.0f) {
            if (!app.scene.joints(demo::LIVE, tt, js).ok() || !app.scene.joints(demo::WALK, tt, ws).ok()) continue;
            for (size_t l = 0; l < app.scene.legs.size(); ++l) {
                const pw_vec3& a = js[app.scene.legs[l].ankle];
                const pw_vec3& w = ws[app.scene.legs[l].ankle];
                char row[240];
                std::snprintf(row, sizeof row, "ankle %.6f %zu %.7g %.7g %.7g %.7g %.7g %.7g\n", tt, l, a.x + v.x * tt,
                              a.y, a.z + v.z * tt, w.x + v.x * tt, w.y, w.z + v.z * tt);
                dump << row;
            }
        }
    }
    // the gait's schedule and its ankles in the world at 60 fps from 0 to the
    // span's end, with each leg's contact weight, for the checker's planted-foot skate
    if (dump && app.scene.has_gait && std::find(views.begin(), views.end(), int(demo::GAIT)) != views.end()) {
        char row[200];
        for (const auto& k : app.scene.gait_speeds) {
            std::snprintf(row, sizeof row, "gaitspeed %.9g %.9g\n", k.first, k.second);
            dump << row;
        }
        std::vector<pw_quat> rot(app.scene.skeleton.bone_count().value());
        std::vector<pw_vec3> js;
        pw_vec3 root{};
        const demo::Scene& sc = app.scene;
        demo::Scene::GaitStep each = [&](float tt, const demo::Scene::GaitFrame& g, const std::vector<pw_quat>& r,
                                         const pw_vec3& rt) {
            if (!sc.skeleton.joint_positions(r, &rt, js).ok()) return;
            for (size_t l = 0; l < sc.legs.size(); ++l) {
                const pw_vec3& a = js[sc.legs[l].ankle];
                std::snprintf(row, sizeof row, "gaitankle %.6f %zu %.4f %.7g %.7g %.7g\n", tt, l, g.contact[l],
                              a.x + sc.forward.x * g.travelled, a.y, a.z + sc.forward.z * g.travelled);
                dump << row;
            }
        };
        if (!sc.gait_motion(t1, rot, root, nullptr, &each).ok()) {
            std::fprintf(stderr, "posewarp_demo: gait: %s\n", posewarp::last_error().c_str());
            return 1;
        }
    }
    std::string sheet_path = o.out + "/contact_sheet.png";
    if (!stbi_write_png(sheet_path.c_str(), tw * cols, th * int(views.size()), 3, sheet.data(), tw * cols * 3)) {
        std::fprintf(stderr, "posewarp_demo: cannot write %s\n", sheet_path.c_str());
        return 1;
    }
    std::printf("posewarp_demo: wrote %d frames of %zu views to %s, and %s\n", o.frames, views.size(), o.out.c_str(),
                sheet_path.c_str());
    return 0;
}

/// Interactive: draws until the window closes, time looping over the span
/// plus a second and a half of walk. Returns the exit code.
int run_window(App& app, GLFWwindow* win) {
    app.view = app.opt.view ? app.opt.view : 7;
    auto span = app.span();
    float loop_end = span.second + 1.5f;
    double last = glfwGetTime();
    while (!glfwWindowShouldClose(win)) {
        double now = glfwGetTime();
        if (!app.paused) app.t += float(now - last);
        if (app.t > loop_end) {
            app.t = 0.0f;
            // the gait starts again at the speed it had
            if (!app.scene.gait_speeds.empty())
                app.scene.gait_speeds = {{0.0f, app.scene.gait_speed_at(loop_end)}};
        }
        last = now;
        int fw, fh;
        glfwGetFramebufferSize(win, &fw, &fh);
        if (!app.frame(fw, fh)) {
            std::fprintf(stderr, "posewarp_demo: %s\n", app.error.c_str());
            return 1;
        }
        glfwSwapBuffers(win);
        glfwPollEvents();
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    if (int rc = parse_options(argc, argv, o); rc >= 0) return rc;

    App app;
    app.opt = o;
    g_app = &app;
    app.overlay = o.overlay;
    app.help = o.help;
    app.scene.feet_on = o.feet;
    app.scene.terrain = o.terrain;
    app.scene.terrain_ignored = o.broken == "ground";
    app.scene.gait_locks_dropped = o.broken == "gait";
    if (std::string e = app.scene.build(o.walk, o.pose); !e.empty()) {
        std::fprintf(stderr, "posewarp_demo: %s\n", e.c_str());
        return 1;
    }
    if (!app.scene.unmatched.empty()) {
        std::string names;
        for (const std::string& n : app.scene.unmatched) names += (names.empty() ? "" : ", ") + n;
        std::printf("posewarp_demo: %zu bones of the walk have no bone of that name in the pose and keep the walk's motion: %s\n",
                    app.scene.unmatched.size(), names.c_str());
    }
    for (int k = 0; k < 5; ++k)
        if (o.pose == demo::pose_names[k]) app.pose_index = k;
    if (app.scene.has_gait) {
        // the gait's speed: headless, three speeds over the span (half the
        // walk's, between the two, one and a half times the run's); in a
        // window, between the two until Up or Down
        float sw = app.scene.gait_walk_speed, sr = app.scene.gait_run_speed;
        auto [t0, t1] = app.span();
        if (o.headless)
            app.scene.gait_speeds = {{0.0f, 0.5f * sw}, {t0 + (t1 - t0) / 3.0f, 0.5f * (sw + sr)},
                                     {t0 + 2.0f * (t1 - t0) / 3.0f, 1.5f * sr}};
        else
            app.scene.gait_speeds = {{0.0f, 0.5f * (sw + sr)}};
    }
    if (o.headless && !make_dir(o.out)) {
        std::fprintf(stderr, "posewarp_demo: cannot write to output folder %s\n", o.out.c_str());
        return 1;
    }
    std::ofstream dump;
    if (!o.dump.empty()) {
        dump.open(o.dump);
        if (!dump) {
            std::fprintf(stderr, "posewarp_demo: cannot write %s\n", o.dump.c_str());
            return 1;
        }
    }
    GLFWwindow* win = open_window(o);
    if (!win) return 1;
    int rc = 1;
    if (!app.gl.init()) {
        std::fprintf(stderr, "posewarp_demo: shaders failed to build\n");
    } else {
        glEnable(GL_DEPTH_TEST);
        rc = o.headless ? capture(app, win, dump) : run_window(app, win);
    }
    glfwDestroyWindow(win);
    glfwTerminate();
    return rc;
}
