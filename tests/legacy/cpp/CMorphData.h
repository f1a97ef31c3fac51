#ifndef _CMORPHDATA_H_
#define _CMORPHDATA_H_

#include "common.h"
namespace IE
{
class CMorphData
{
public:
    CMorphData();
    virtual ~CMorphData();

    void shutdown();
    void initA(CEntityComponentRef<Models::IAnimation> &Animation, float warpLength);
    void initB(float warpLength, int samplingRate, int noBoneTracks);

    float    m_warpLength;
    int      m_samplingRate;
    int      m_noSamples;
    int      m_noBoneTracks;
    int      m_noFrequencyBands;

    BONE_SAMPLES *    m_pBoneSampleArray;
    SIGNAL *          m_pSignalArray;
    SIGNAL *          m_pBandPassArray;
};
} // end namespace IE
#endif
