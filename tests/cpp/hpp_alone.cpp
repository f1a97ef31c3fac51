// posewarp.hpp compiles on its own, with nothing included before it.
#include "posewarp.hpp"

int hpp_alone_probe() { return posewarp::Status{}.ok() ? 0 : 1; }
