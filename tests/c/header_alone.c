/* The header compiles on its own (nothing included before it) as strict C11. */
#include "posewarp.h"

int main(void) {
    pw_warp_config c = pw_warp_config_default();
    return (c.window.rate == 15.0f && PW_OK == 0) ? 0 : 1;
}
