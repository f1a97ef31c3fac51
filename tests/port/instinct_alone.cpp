// The port kit compiles on its own in a translation unit of its own.
#include <posewarp/instinct.hpp>

IE::ieResult instinct_alone_probe() { return IE::IE_S_OK; }
