// Second translation unit including posewarp.hpp: duplicate definitions of
// non-inline functions would fail the link of cpp_hpp.
#include "posewarp.hpp"

int second_tu_checks() {
    auto run = posewarp::Clip::builtin("run");
    if (!run.ok()) return 1;
    auto d = run.value().duration();
    return d.ok() && d.value() > 0.6f && d.value() < 0.8f ? 0 : 1;
}
