#ifndef __CWARPING_H_
#define __CWARPING_H_

#include "CMorphData.h"
#include "common.h"

namespace IE
{
    struct QSIGNAL_BONE
    {
        float *      time;
        QUATERNION * pSigQuaternion;
    };
    struct QSIGNAL
    {
        QSIGNAL_BONE * SignalBone;
    };
    class CWarping
    {
    public:

        float          m_WarpStartTime;
        float          m_WarpEndTime;
        // constructor
        // CHANGED: every pointer member initialised.
        CWarping()
        :   m_Time(0.0f),
            m_pRootPositions(0),
            m_pBoneSampleArray(0),
            m_pSignalArray(0), m_pQLowPassArray(0), m_pQDisplayArray(0),
            m_pQBlendedWarpDisplayArray(0), m_pQ1PassDisplayArray(0), m_pEDisplayArray(0),
            m_BlendedWarpSize(0), m_TimeWarp(false)
        {}

        // destructor
        ~CWarping()
        {}

        CMorphData m_Result;
        CMorphData m_Source;
        CMorphData m_BlendedAnim;
        CMorphData m_BlendedWarp;

        // initialization function, takes an animation and a target pose to warp the animation to.
        ieResult init(CEntityComponentRef<Models::IAnimation> &source_anim,
                    CEntityComponentRef<Models::IAnimation> &target_anim);

        void shutdown();

// sets the time. Used for getting the right part of the animation back to apply to the bones to animate them.
ieResult setTime(float time, CEntityComponentRef<Models::IAnimation> &Animation);

// converts a quaternion to an euler
ieResult convertToEuler(const QUATERNION & q,
                       EULER & result );

// converts an euler to a quaternion
ieResult convertToQuaternion(const EULER & e,
                             QUATERNION & result);

// returns the time
float getTime()
{
    return m_Time;
}

ieResult getRotation(ieUInt16 index,
                    QUATERNION* pRot,
                    float time);

ieResult getLowPassRotation(ieUInt16 boneIndex,
                            QUATERNION & Rot,
                            ieUInt16 lowPassIndex,
                            float time);

ieResult get1PassRotation(ieUInt16 index, QUATERNION* pRot, float time);

ieResult getPosition(ieUInt16 index,
                    VECTOR * pPos,
                    float time);

ieResult getMorphedRotation(ieUInt16 index,
                            QUATERNION* pRot,
                            float time);

ieResult SampleAnimation(CMorphData &data, CEntityComponentRef<Models::IAnimation> &Animation);

ieResult calculateLowPass(CMorphData &data);
ieResult eulerBandPass(CMorphData &data);
ieResult eulerSumPassBands(CMorphData &data);
ieResult fillQDisplayArray(CMorphData &data);
ieResult fillQSignalArray(CMorphData &data);
ieResult convertAnimToEulers(CMorphData &anim);
ieResult fillNonFilteredTimeWarpQDisplayArray();
ieResult eulerSumMorphed();
ieResult fillMorphedQDisplayArray();
ieResult calculateResultLowPass(CMorphData &data);
ieResult getBlendedWarp(float walk1, float blend1, float warp, float blend2,
                       CEntityComponentRef<Models::IAnimation> &Animation );
ieResult getBlendedWarpRotation(ieUInt16 boneIndex,
                                QUATERNION & Rot,
                                float time);

ieResult WarpAnimPose();

// CHANGED: public, so the bridge can read the intermediate arrays.
float          m_Time;

float          m_WarpPeriodLength;
float          m_warpWeight;

ieInt16        m_NumSamples;

BONE_SAMPLES * m_pBoneSampleArray;
SIGNAL *       m_pSignalArray;

QSIGNAL *      m_pQLowPassArray;
BONE_SAMPLES * m_pQDisplayArray;
BONE_SAMPLES * m_pQBlendedWarpDisplayArray;
BONE_SAMPLES * m_pQ1PassDisplayArray;
VECTOR *       m_pRootPositions;
SIGNAL_BONE *  m_pEDisplayArray;
// CHANGED: the size of m_pQBlendedWarpDisplayArray, kept to guard the reads past its end.
int            m_BlendedWarpSize;
// ADDED for the bridge: run init's commented-out time warp (CSederberg).
bool           m_TimeWarp;
};

} //namespace IE
#endif
