// common.h, as in the thesis's appendix B (the Instinct includes replaced by the stand-in).
#ifndef _COMMON_H_
#define _COMMON_H_

// CHANGED: the Instinct headers (ieCore/System.h, IAnimation.h, Quaternion.h, Vector.h) -> the stand-in.
#include "ie.h"
#include <fstream>
#include <math.h>
#include <vector>

namespace IE
{
// holds positions of an animation, along with the time of each
// position
struct POS_KEY
{
    float    time;
    VECTOR   pos;
};

// holds rotations of an animation, along with the time of each
// rotation
struct ROT_KEY
{
    float    time;
    QUATERNION rot;
};

// bone samples use this structure. Each sample can hold the
// rotation and position of a bone at each sample time.
struct BONE_SAMPLES
{
    ROT_KEY*    pRotKeys;
    POS_KEY*    pPosKeys;
};

struct EULER
{
    float x;
    float y;
    float z;
};

// The euler version of a sample of an animation.
struct SIGNAL_BONE
{
    float *      time;
    EULER *      pSigEuler;
};

struct SIGNAL
{
    SIGNAL_BONE * SignalBone;
};

} // end namespace

struct MYPOINT
{
    float x;
    float y;
};

#endif
