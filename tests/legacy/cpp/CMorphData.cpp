// CMorphData.cpp, as in the thesis's appendix B.
#include "CMorphData.h"

// The sampling rate used for sampling an animation. If it is
// change here, it must also be changed in CWarping.cpp
const int SAMPLING_RATE = 15;

namespace IE
{
CMorphData::CMorphData()
:   m_warpLength(0.0f),
    m_samplingRate(0),
    m_noSamples(0),
    m_noBoneTracks(0),
    m_noFrequencyBands(0),
    // CHANGED: pointers initialised, so an unused object is safe to destroy.
    m_pBoneSampleArray(0),
    m_pSignalArray(0),
    m_pBandPassArray(0)
{}

CMorphData::~CMorphData() {}

// RECONSTRUCTED (the page is missing): the arena frees everything at the end of a run.
void CMorphData::shutdown() {}

void CMorphData::initA(CEntityComponentRef<Models::IAnimation> &Animation, float warpLength)
{
    initB(warpLength, SAMPLING_RATE, Animation->getNumBones());
}

void CMorphData::initB(float warpLength, int samplingRate, int noBoneTracks)
{
    // Get the length of the animation
    m_warpLength = warpLength;
    // Want to sample at 15 Hz (15 times a second).
    m_samplingRate = SAMPLING_RATE;
    (void)samplingRate; // as in the original: the argument is ignored

    // get the number of samples to be taken.
    m_noSamples = (int)(m_warpLength * m_samplingRate) + 1;

    // get the number of bones in the skeleton
    m_noBoneTracks = noBoneTracks;

    // set up the Bone Sample Array
    ieInt16 i;
    m_pBoneSampleArray = ieNewDataArray(BONE_SAMPLES, m_noBoneTracks);
    for( i = 0; i < m_noBoneTracks; i++)
    {
        m_pBoneSampleArray[i].pRotKeys = ieNewDataArray(ROT_KEY, m_noSamples);
        m_pBoneSampleArray[i].pPosKeys = ieNewDataArray(POS_KEY, m_noSamples);
    }

    // get number of frequency bands
    float n = 0.0f;
    float base = 2.0f;
    float result = 0.0f;
    do
    {
        result = pow( base, n );
        n++;
    }
    while ( result <= m_noSamples );
    m_noFrequencyBands = static_cast<int>(n) - 2;

    // set up the signal array
    m_pSignalArray = ieNewDataArray(SIGNAL, ( m_noFrequencyBands + 1 ) );

    // Make an array in each signal to hold the data for that signal
    // CHANGED: also for the extra (m_noFrequencyBands-th) entry, which the
    // original allocates but leaves unset; calculateResultLowPass may use it.
    for ( i = 0; i < m_noFrequencyBands + 1; i++ )
    {
        m_pSignalArray[i].SignalBone = ieNewDataArray(SIGNAL_BONE, m_noBoneTracks );
    }

    // Make an array in each bone in each signal to hold the euler values for each signal
    for ( i = 0; i < m_noFrequencyBands + 1; i++ )
    {
        for (int j = 0; j < m_noBoneTracks; j++ )
        {
            m_pSignalArray[i].SignalBone[j].pSigEuler = ieNewDataArray(EULER, m_noSamples);
            m_pSignalArray[i].SignalBone[j].time = ieNewDataArray(float, m_noSamples);
        }
    }

    // set up the Band Pass Array
    // CHANGED: at least one entry: convertAnimToEulers writes m_pBandPassArray[0]
    // even for windows too short to have a band.
    int bandArrays = m_noFrequencyBands > 0 ? m_noFrequencyBands : 1;
    m_pBandPassArray = ieNewDataArray(SIGNAL, bandArrays);
    for( i = 0; i < bandArrays; i++)
    {
        // In each band pass, a track for each bone
        m_pBandPassArray[i].SignalBone = ieNewDataArray(SIGNAL_BONE, m_noBoneTracks);
    }

    for( i = 0; i < bandArrays; i++)
    {
        for(int j = 0; j < m_noBoneTracks; j++)
        {
            // In each bone track, set aside an euler variable for each sample.
            m_pBandPassArray[i].SignalBone[j].pSigEuler = ieNewDataArray(EULER, m_noSamples);
            m_pBandPassArray[i].SignalBone[j].time = ieNewDataArray(float, m_noSamples);
        }
    }
}
} // end namespace IE
