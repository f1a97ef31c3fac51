// Compares two Example1 printouts row by row (tests/port/run.cmake):
//   compare A B [MODE=TOL ...]
// Rows are "mode frame time bone x y z w" or "mode frame time bone FAIL code".
// Rotations are compared as rotations (q and -q are one), by the angle
// between them; the default tolerance is 1e-5 rad. A FAIL must face a FAIL.
// Prints each mode's largest angle and row count; exits 1 on any difference.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {
struct Row {
    int mode = 0, frame = 0;
    unsigned bone = 0;
    double t = 0;
    bool fail = false;
    double q[4] = {0, 0, 0, 0};
};

bool parse(const std::string& line, Row& r) {
    std::istringstream s(line);
    std::string word;
    if (!(s >> r.mode >> r.frame >> r.t >> r.bone >> word)) return false;
    if (word == "FAIL") {
        r.fail = true;
        return true;
    }
    r.q[0] = std::strtod(word.c_str(), nullptr);
    return bool(s >> r.q[1] >> r.q[2] >> r.q[3]);
}

// The angle between two rotations: 2 atan2(|a - s b|, |a + s b|), s the sign of a.b.
double angle(const double* a, const double* b) {
    double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    double s = dot < 0 ? -1 : 1, d = 0, p = 0;
    for (int i = 0; i < 4; ++i) {
        d += (a[i] - s * b[i]) * (a[i] - s * b[i]);
        p += (a[i] + s * b[i]) * (a[i] + s * b[i]);
    }
    return 2 * std::atan2(std::sqrt(d), std::sqrt(p));
}
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: compare A B [MODE=TOL ...]\n");
        return 2;
    }
    std::map<int, double> tol;
    for (int m = 1; m <= 7; ++m) tol[m] = 1e-5;
    for (int a = 3; a < argc; ++a) {
        int m = 0;
        double t = 0;
        if (std::sscanf(argv[a], "%d=%lf", &m, &t) != 2) return 2;
        tol[m] = t;
    }
    std::ifstream fa(argv[1]), fb(argv[2]);
    if (!fa || !fb) {
        std::printf("compare: cannot open %s or %s\n", argv[1], argv[2]);
        return 1;
    }
    std::map<int, double> worst;
    std::map<int, long> rows, fails;
    std::string la, lb;
    long line = 0, bad = 0;
    while (true) {
        bool ga = bool(std::getline(fa, la)), gb = bool(std::getline(fb, lb));
        if (!ga && !gb) break;
        ++line;
        Row a, b;
        if (ga != gb || !parse(la, a) || !parse(lb, b) || a.mode != b.mode || a.frame != b.frame || a.bone != b.bone) {
            std::printf("compare: line %ld differs in shape:\n  %s\n  %s\n", line, la.c_str(), lb.c_str());
            return 1;
        }
        rows[a.mode]++;
        if (a.fail || b.fail) {
            if (a.fail != b.fail) {
                if (bad++ < 10) std::printf("compare: line %ld: one fails, the other does not:\n  %s\n  %s\n", line, la.c_str(), lb.c_str());
            } else {
                fails[a.mode]++;
            }
            continue;
        }
        double e = angle(a.q, b.q);
        if (!(e <= tol[a.mode])) {
            if (bad++ < 10) std::printf("compare: line %ld: %.3g rad apart (mode %d tolerance %g):\n  %s\n  %s\n", line, e, a.mode, tol[a.mode], la.c_str(), lb.c_str());
        }
        if (e > worst[a.mode] || std::isnan(e)) worst[a.mode] = e;
    }
    for (auto& r : rows)
        std::printf("mode %d: %ld rows, %ld failing in both, largest difference %.3g rad (tolerance %g)\n", r.first,
                    r.second, fails[r.first], worst[r.first], tol[r.first]);
    if (rows.size() != 7) {
        std::printf("compare: %zu modes, expected 7\n", rows.size());
        return 1;
    }
    if (bad) std::printf("compare: %ld rows differ\n", bad);
    return bad ? 1 : 0;
}
