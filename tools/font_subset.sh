#!/bin/sh
# Writes cli/assets/DejaVuSans-subset.ttf, the font the CLI's figures embed
# (Latin-1, general punctuation, the minus sign, degree, micro, times), from
# Debian's fonts-dejavu-core with fontTools' pyftsubset (`pip install
# fonttools`). Run from the repository root. The license is beside it.
set -e
pyftsubset /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf \
  --unicodes="U+0020-007E,U+00A0-00FF,U+2010-2027,U+2030,U+2032,U+2033,U+2190-2193,U+2212,U+2248,U+2264,U+2265,U+03BC" \
  --layout-features='' --no-hinting --desubroutinize --drop-tables+=FFTM \
  --output-file=cli/assets/DejaVuSans-subset.ttf
