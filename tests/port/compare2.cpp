// Compares two printouts of tests/port/program2.cpp row by row:
//   compare2 KIT ORIGINAL [--known PREFIX:ROWS ...]
// Rows must carry the same labels in the same order. Q rows (rotations) are
// compared component by component, as the arrays hold them (a read, whose
// label holds ".get", as a rotation: q and -q are one), E and F rows by
// absolute difference (positions relative to their size), I rows exactly, and an X (a read the original makes
// past an array) must face an X. Tolerance 1e-5.
//
// Rows under a --known prefix are divergences docs/PORTING.md states: up
// to ROWS of them may differ, and are reported, not failed; more than ROWS
// fail, and a known prefix under which nothing differs fails (the list is
// stale). Prints each section's rows,
// differences and largest difference; exits 1 on any other difference.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {
struct Row {
    char kind = 0;
    std::string label;
    std::vector<double> v;
};

bool parse(const std::string& line, Row& r) {
    std::istringstream s(line);
    std::string kind;
    if (!(s >> kind >> r.label) || kind.size() != 1) return false;
    r.kind = kind[0];
    for (double d; s >> d;) r.v.push_back(d);
    return true;
}

double difference(const Row& a, const Row& b) {
    if (a.kind != b.kind || a.v.size() != b.v.size()) return INFINITY;
    double d = 0, flipped = 0;
    for (size_t i = 0; i < a.v.size(); ++i) {
        d = std::max(d, std::fabs(a.v[i] - b.v[i]));
        flipped = std::max(flipped, std::fabs(a.v[i] + b.v[i]));
    }
    if (a.kind == 'I') return d == 0 ? 0 : INFINITY;
    // positions (skeleton units: CMU's are centimetres, 20 and more) relative to their size
    if (a.label.find(".pos") != std::string::npos) {
        double size = 1;
        for (double v : b.v) size = std::max(size, std::fabs(v));
        return d / size;
    }
    if (a.kind == 'Q' && a.label.find(".get") != std::string::npos) return std::min(d, flipped);
    return d;
}

// "A.frame.12.get1Pass.3" -> "A.get1Pass"; "A.Result.signal.1.4.7" -> "A.Result.signal"
std::string section(const std::string& label) {
    std::string out, part;
    std::istringstream s(label);
    while (std::getline(s, part, '.')) {
        bool number = !part.empty() && part.find_first_not_of("0123456789") == std::string::npos;
        if (number || part == "frame" || part == "t") continue;
        out += (out.empty() ? "" : ".") + part;
    }
    return out;
}

struct Tally {
    long rows = 0, differ = 0;
    double worst = 0;
    std::string first;
};
}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: compare2 KIT ORIGINAL [--known PREFIX ...]\n");
        return 2;
    }
    std::vector<std::string> known;
    std::map<std::string, long> allowed;
    for (int a = 3; a < argc; ++a) {
        if (std::string(argv[a]) != "--known" || a + 1 >= argc) return 2;
        std::string k = argv[++a];
        size_t colon = k.rfind(':');
        if (colon == std::string::npos) return 2;
        known.push_back(k.substr(0, colon));
        allowed[known.back()] = std::atol(k.c_str() + colon + 1);
    }
    std::ifstream fa(argv[1]), fb(argv[2]);
    if (!fa || !fb) {
        std::fprintf(stderr, "compare2: cannot read %s or %s\n", argv[1], argv[2]);
        return 2;
    }
    const double tol = 1e-5;
    std::map<std::string, Tally> sections;
    std::map<std::string, long> knownDiffer;
    long line = 0, bad = 0;
    std::string la, lb;
    while (true) {
        bool ga = bool(std::getline(fa, la)), gb = bool(std::getline(fb, lb));
        if (!ga && !gb) break;
        ++line;
        Row a, b;
        if (!ga || !gb || !parse(la, a) || !parse(lb, b) || a.label != b.label) {
            std::printf("compare2: line %ld: the programs part ways:\n  kit:      %s\n  original: %s\n", line,
                        ga ? la.c_str() : "(end)", gb ? lb.c_str() : "(end)");
            return 1;
        }
        double d = difference(a, b);
        std::string sec = section(a.label);
        Tally& t = sections[sec];
        ++t.rows;
        if (d > tol) {
            ++t.differ;
            auto values = [](const std::string& l) {
                size_t k = l.find(' ', 2);
                return k == std::string::npos ? std::string(" X") : l.substr(k);
            };
            if (t.first.empty()) t.first = a.label + " (kit" + values(la) + ", original" + values(lb) + ")";
            std::string prefix;
            for (const std::string& k : known)
                if (a.label.compare(0, k.size(), k) == 0) prefix = k;
            if (prefix.empty()) ++bad;
            else ++knownDiffer[prefix];
        }
        if (std::isfinite(d)) t.worst = std::max(t.worst, d);
        else t.worst = INFINITY;
    }
    long rows = 0;
    for (const auto& [name, t] : sections) {
        rows += t.rows;
        std::printf("%-36s %7ld rows %7ld differ  largest %.3g%s%s\n", name.c_str(), t.rows, t.differ, t.worst,
                    t.differ ? "  first: " : "", t.differ ? t.first.c_str() : "");
    }
    int stale = 0;
    for (const std::string& k : known) {
        std::printf("known divergence %s: %ld rows differ (at most %ld stated)\n", k.c_str(), knownDiffer[k], allowed[k]);
        if (knownDiffer[k] == 0) {
            std::printf("compare2: nothing differs under the known divergence %s: the list is stale\n", k.c_str());
            ++stale;
        } else if (knownDiffer[k] > allowed[k]) {
            std::printf("compare2: %ld rows differ under %s, more than the %ld stated\n", knownDiffer[k], k.c_str(),
                        allowed[k]);
            ++stale;
        }
    }
    std::printf("compare2: %ld rows, %ld differ outside the known divergences\n", rows, bad);
    return bad || stale ? 1 : 0;
}
