// posewarp stick-man demo: the thesis's seven views of the warp (Example1),
// the walk + run jog, and a signal panel like figures 7.1 to 7.10.
//
//   posewarp_demo [--headless] [--frames N] [--out DIR] [--view V] [--pose NAME]
//                 [--dump FILE] [--size WxH]
//
// Keys: 1-7 the views, 8 the jog, 9 the live layer, P next pose, B next
// low-pass band, G toggle the band gains, [ ] the jog's weight, N/C the
// panel's bone and channel; in the live layer W/S the pose's weight, E/X the
// second pose's (arms raised), M its upper-body mask, Q Euler/quaternion form,
// F the feet pass (planted feet stay put; the ground shows where);
// space pause, left/right scrub, A/D or a mouse drag orbit, Esc quit.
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
    std::string pose = "crouch";
    std::string dump;
    int width = 640, height = 400;
};

int usage(const char* msg) {
    std::fprintf(stderr,
                 "posewarp_demo: %s\nusage: posewarp_demo [--headless] [--frames N] [--out DIR] [--view 1-8] "
                 "[--pose NAME] [--dump FILE] [--size WxH]\n",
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
    bool paused = false;
    size_t panel_bone = 13;
    int panel_channel = 0;
    std::vector<pw_vec3> joints;
    std::string error;

    glm::mat4 camera(int w, int h) const {
        glm::vec3 root = joints.empty() ? glm::vec3(0, 1, 0) : glm::vec3(joints[0].x, joints[0].y, joints[0].z);
        glm::vec3 target(root.x, 0.9f, root.z);
        glm::vec3 eye = target + glm::vec3(3.2f * std::sin(orbit), 0.9f, 3.2f * std::cos(orbit));
        return glm::perspective(glm::radians(45.0f), float(w) / float(h), 0.1f, 50.0f) *
               glm::lookAt(eye, target, glm::vec3(0, 1, 0));
    }

    /// Draws one frame at the current time; fills `joints`.
    bool frame(int w, int h) {
        auto s = scene.joints(view, t, joints);
        if (!s) {
            error = s.message;
            return false;
        }
        glViewport(0, 0, w, h);
        glClearColor(0.93f, 0.94f, 0.96f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glm::mat4 vp = camera(w, h);
        std::vector<Vertex> lines;
        for (int k = -10; k <= 10; ++k) {  // ground grid
            float c = k == 0 ? 0.55f : 0.75f;
            lines.push_back({float(k) * 0.5f, 0, -5, c, c, c});
            lines.push_back({float(k) * 0.5f, 0, 5, c, c, c});
            lines.push_back({-5, 0, float(k) * 0.5f, c, c, c});
            lines.push_back({5, 0, float(k) * 0.5f, c, c, c});
        }
        // in the live layer with the feet pass: a cross on the ground under
        // each planted ankle (green) and a dot for a free one (grey)
        if (view == demo::LIVE && scene.feet_on && !joints.empty()) {
            std::vector<pw_leg> legs;
            if (scene.feet.legs(legs).ok()) {
                for (const pw_leg& leg : legs) {
                    const pw_vec3& a = joints[leg.ankle];
                    bool planted = a.y < 0.09f;
                    float r = planted ? 0.1f : 0.6f, g = planted ? 0.7f : 0.6f, bl = planted ? 0.2f : 0.6f;
                    float e = planted ? 0.08f : 0.03f;
                    lines.push_back({a.x - e, 0.002f, a.z, r, g, bl});
                    lines.push_back({a.x + e, 0.002f, a.z, r, g, bl});
                    lines.push_back({a.x, 0.002f, a.z - e, r, g, bl});
                    lines.push_back({a.x, 0.002f, a.z + e, r, g, bl});
                }
            }
        }
        gl.draw(lines, GL_LINES, vp);
        lines.clear();
        for (size_t b = 0; b < joints.size(); ++b) {  // bones between joints
            int p = scene.skeleton.parent(b).value();
            if (p < 0) continue;
            bool left = scene.skeleton.name(b).value().find("_l") != std::string::npos;
            float r = left ? 0.85f : 0.15f, g = 0.25f, bl = left ? 0.2f : 0.75f;
            lines.push_back({joints[p].x, joints[p].y, joints[p].z, r, g, bl});
            lines.push_back({joints[b].x, joints[b].y, joints[b].z, r, g, bl});
        }
        glLineWidth(3.0f);
        gl.draw(lines, GL_LINES, vp);
        glLineWidth(1.0f);
        std::vector<Vertex> pts;
        for (auto& j : joints) pts.push_back({j.x, j.y, j.z, 0.1f, 0.1f, 0.1f});
        glPointSize(5.0f);
        gl.draw(pts, GL_POINTS, vp);
        panel(w, h);
        hud(w, h);
        return true;
    }

    /// The signal panel: thigh pitch of the walk, the pose, the warp and the blend over time.
    void panel(int w, int h) {
        glm::mat4 ortho = glm::ortho(0.0f, float(w), 0.0f, float(h));
        float x0 = w * 0.62f, y0 = 12.0f, pw = w * 0.36f, ph = h * 0.28f;
        std::vector<Vertex> v;
        auto box = [&](float a, float b, float c, float d, float g) {
            v.push_back({a, b, 0, g, g, g}); v.push_back({c, b, 0, g, g, g});
            v.push_back({c, b, 0, g, g, g}); v.push_back({c, d, 0, g, g, g});
            v.push_back({c, d, 0, g, g, g}); v.push_back({a, d, 0, g, g, g});
            v.push_back({a, d, 0, g, g, g}); v.push_back({a, b, 0, g, g, g});
        };
        box(x0, y0, x0 + pw, y0 + ph, 0.5f);
        auto src = scene.warp.morph_data(PW_MORPH_SOURCE), res = scene.warp.morph_data(PW_MORPH_RESULT);
        std::vector<float> walk, warped, times;
        const size_t bone = panel_bone;
        const pw_channel ch = static_cast<pw_channel>(panel_channel);
        if (src && res && src.value().signal(bone, ch, walk).ok() && res.value().signal(bone, ch, warped).ok() &&
            src.value().sample_times(times).ok()) {
            float lo = 1e9f, hi = -1e9f;
            for (float a : walk) { lo = std::min(lo, a); hi = std::max(hi, a); }
            for (float a : warped) { lo = std::min(lo, a); hi = std::max(hi, a); }
            pw_euler pe{};
            pw_warping_pose_euler(scene.warp.get(), bone, &pe);
            const float pv = ch == PW_CHANNEL_PITCH ? pe.pitch : ch == PW_CHANNEL_HEADING ? pe.heading : pe.bank;
            lo = std::min(lo, pv) - 0.05f;
            hi = std::max(hi, pv) + 0.05f;
            // the time axis: the window the library sampled, half a second either side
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
            v.push_back({X(t), y0, 0, 0, 0, 0});
            v.push_back({X(t), y0 + ph, 0, 0, 0, 0});
        }
        gl.draw(v, GL_LINES, ortho);
        std::vector<Vertex> txt;
        static const char* chn[] = {"pitch", "heading", "bank"};
        std::string label = scene.skeleton.name(bone).value() + " " + chn[panel_channel] + ": walk  warp  blend  pose";
        font::text(txt, label.c_str(), x0, y0 + ph + 4, 1.0f, 0.2f, 0.2f, 0.2f);
        gl.draw(txt, GL_TRIANGLES, ortho);
    }

    std::string live_hud() const {
        char b[160];
        std::snprintf(b, sizeof b, " | %s %.1f, arms %.1f%s | %s", scene.pose_name.c_str(), scene.live_weights[0],
                      scene.live_weights[1], scene.upper_body ? " upper body" : "",
                      scene.quaternion_form ? "quaternion" : "Euler");
        if (scene.feet_on) std::strncat(b, " | feet", sizeof b - std::strlen(b) - 1);
        return b;
    }

    void hud(int w, int h) {
        char line[256];
        std::string extra = view == demo::LOW_PASS ? " | band " + std::to_string(scene.band)
                            : view == demo::JOG    ? " | jog weight " + std::to_string(scene.jog_weight).substr(0, 4)
                            : view == demo::LIVE   ? live_hud()
                                                   : "";
        std::snprintf(line, sizeof line, "%d %s | pose %s | t %.2f s | warp weight %.2f%s", view, demo::view_name(view),
                      scene.pose_name.c_str(), t, scene.warp.weight(t).value(), extra.c_str());
        std::vector<Vertex> txt;
        font::text(txt, line, 8, float(h) - 18, 1.5f, 0.1f, 0.1f, 0.1f);
        gl.draw(txt, GL_TRIANGLES, glm::ortho(0.0f, float(w), 0.0f, float(h)));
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
    // the live layer: the weights (any value: past 1 exaggerates, below 0 inverts)
    if (key == GLFW_KEY_W || key == GLFW_KEY_S) a.scene.live_weights[0] += key == GLFW_KEY_W ? 0.1f : -0.1f;
    if (key == GLFW_KEY_E || key == GLFW_KEY_X) a.scene.live_weights[1] += key == GLFW_KEY_E ? 0.1f : -0.1f;
    if (key == GLFW_KEY_M) a.scene.upper_body = !a.scene.upper_body;
    if (key == GLFW_KEY_Q) a.scene.quaternion_form = !a.scene.quaternion_form;
    if (key == GLFW_KEY_F) a.scene.feet_on = !a.scene.feet_on;
    if (key == GLFW_KEY_P) {
        a.pose_index = (a.pose_index + 1) % 5;
        a.error = a.scene.build(demo::pose_names[a.pose_index]);
    }
    if (key == GLFW_KEY_B) a.scene.band = (a.scene.band + 1) % 5;
    if (key == GLFW_KEY_G) {
        a.scene.gains_on = !a.scene.gains_on;
    }
    if (key == GLFW_KEY_LEFT_BRACKET || key == GLFW_KEY_RIGHT_BRACKET) {
        a.scene.jog_weight = std::clamp(a.scene.jog_weight + (key == GLFW_KEY_LEFT_BRACKET ? -0.1f : 0.1f), 0.0f, 1.0f);
        a.error = a.scene.rebuild_jog();
    }
    if (key == GLFW_KEY_N) a.panel_bone = (a.panel_bone + 1) % a.scene.skeleton.bone_count().value();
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
        else if (a == "--dump") o.dump = next("--dump");
        else if (a == "--size") {
            if (std::sscanf(next("--size"), "%dx%d", &o.width, &o.height) != 2) return usage("--size takes WxH");
        } else if (a == "--help" || a == "-h") {
            usage("help");
            return 0;
        } else return usage(("unknown option " + a).c_str());
    }
    if (o.frames < 1 || o.frames > 10000) return usage("--frames takes 1 to 10000");
    if (o.view < 0 || o.view > demo::VIEWS) return usage("--view takes 1 to 9");
    if (o.width < 64 || o.height < 64 || o.width > 4096 || o.height > 4096) return usage("--size out of range");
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

/// The times the demo plays: the warp's window, half a second either side.
std::pair<float, float> time_span(const demo::Scene& scene) {
    auto c = scene.warp.config();
    if (!c) return {1.5f, 6.5f};
    return {c.value().window.start - 0.5f, c.value().window.end + 0.5f};
}

/// Writes one joint row per joint of the frame just drawn to `dump`.
void dump_joints(App& app, int fw, int fh, int f, std::ofstream& dump) {
    glm::mat4 vp = app.camera(fw, fh);
    for (size_t j = 0; j < app.joints.size(); ++j) {
        glm::vec4 c = vp * glm::vec4(app.joints[j].x, app.joints[j].y, app.joints[j].z, 1.0f);
        float sx = (c.x / c.w * 0.5f + 0.5f) * fw, sy = (c.y / c.w * 0.5f + 0.5f) * fh;
        char row[256];
        std::snprintf(row, sizeof row, "%d %d %.6f %zu %.7g %.7g %.7g %.2f %.2f\n", app.view, f, app.t, j,
                      app.joints[j].x, app.joints[j].y, app.joints[j].z, sx, sy);
        dump << row;
    }
}

/// Headless: every view (or `--view`), `--frames` frames each over the time
/// span, as PNG files and one contact sheet. Returns the exit code.
int capture(App& app, GLFWwindow* win, std::ofstream& dump) {
    const Options& o = app.opt;
    std::vector<int> views;
    if (o.view) views.push_back(o.view);
    else for (int v = 1; v <= demo::VIEWS; ++v) views.push_back(v);
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(win, &fw, &fh);
    std::vector<unsigned char> px(size_t(fw) * fh * 4), flip(px.size());
    // contact sheet: every view's frames at a quarter size, one row per view
    int tw = fw / 4, th = fh / 4, cols = std::min(o.frames, 8);
    std::vector<unsigned char> sheet(size_t(tw) * cols * th * views.size() * 3, 255);
    auto [t0, t1] = time_span(app.scene);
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
    auto span = time_span(app.scene);
    float loop_end = span.second + 1.5f;
    double last = glfwGetTime();
    while (!glfwWindowShouldClose(win)) {
        double now = glfwGetTime();
        if (!app.paused) app.t += float(now - last);
        if (app.t > loop_end) app.t = 0.0f;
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
    if (std::string e = app.scene.build(o.pose); !e.empty()) {
        std::fprintf(stderr, "posewarp_demo: %s\n", e.c_str());
        return 1;
    }
    for (int k = 0; k < 5; ++k)
        if (o.pose == demo::pose_names[k]) app.pose_index = k;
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
