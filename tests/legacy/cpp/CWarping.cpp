// CWarping.cpp: the thesis's appendix B, transcribed. Every change from the
// listing is marked CHANGED; every function rebuilt from a missing page is
// marked RECONSTRUCTED and listed in ../RECONSTRUCTION.md.
#include "CWarping.h"
#include "graph.h"

// The original defines the rate in CMorphData.cpp and says "it must also be
// changed in CWarping.cpp": this is that second copy.
const int SAMPLING_RATE = 15;

namespace IE
{

ieResult CWarping::init(CEntityComponentRef<Models::IAnimation> &SourceAnim,
                      CEntityComponentRef<Models::IAnimation> &TargetAnim)
{
    IE_TRACE

    m_WarpStartTime = 2.0f;
    m_WarpEndTime = 6.0f;
    m_WarpPeriodLength = 4.0f;
    m_warpWeight= 0.0f;

    // Initialize the CMorphData objects
    m_Source.initA(SourceAnim, m_WarpPeriodLength);
    m_BlendedAnim.initA(TargetAnim, m_WarpPeriodLength);
    m_Result.initB(m_WarpPeriodLength, SAMPLING_RATE, SourceAnim->getNumBones());

    // Sample both animations
    SampleAnimation(m_Source, SourceAnim);
    // sample the pose and store the results in m_BlendedAnim
    SampleAnimation(m_BlendedAnim, TargetAnim);

    // Convert the sample animations from quaternions to eulers
    // if the animations are being put through the low pass filters, this is not necessary.
    convertAnimToEulers(m_Source);
    convertAnimToEulers(m_BlendedAnim);

    // This shifts the animation signals so the oscillate about the pose signals.
    WarpAnimPose();

    // Initialize a CSederberg object. This will time warp 2 signals. If the 2 signals have
    // been low passed and band passed, it will timewarp the band passes - a call to
    // eulerSumMorphed is required to sum all the timewarped pass bands.

    // ADDED for the bridge: the original comments these lines out; they run
    // when m_TimeWarp is set (the thesis's 7.3 method, unfiltered).
    if( m_TimeWarp )
    {
        CSederberg(m_Source, m_BlendedAnim, m_Result, m_WarpStartTime, m_WarpEndTime);
        // eulerSumMorphed();

        // when just doing a time warp with no filtering, there is no need to sum pass bands
        // so, eulerSumMorphed is dropped in favour of fillNonFilteredTimeWarpQDisplayArray
        fillNonFilteredTimeWarpQDisplayArray();
    }

    // use this function if the output is noisy
    calculateResultLowPass(m_Result);

    // Set up the blendedWarp animation
    // This sets the times to blend from the walk animation to the warped animation and back
    getBlendedWarp(2.0f, 3.5f, 4.5f, 6.0f, SourceAnim );

    return IE_S_OK;
}

void CWarping::shutdown() {}

ieResult CWarping::setTime(float time, CEntityComponentRef<Models::IAnimation> &Animation)
{
    m_Time = time;
    float AnimationLength = Animation->getLength();

    if(m_Time > AnimationLength)
    {
        // divide floating point time by floating point animation length, cast it to an int.
        // multiply by animation length, to give an int number of animation loops, subtract
        // this from the time, and get the float left over.
        m_Time = m_Time - ( ( static_cast<ieInt16>( m_Time / AnimationLength ) ) * AnimationLength);
    }

    return IE_S_OK;
}

ieResult CWarping::getRotation(ieUInt16 index,
                               QUATERNION* pRot,
                               float time)
{
    // binary search to get the correct samples for interpolation.
    ieInt16 low = -1;
    ieInt16 high = m_Source.m_noSamples;
    ieInt16 element;
    while(( element = ( high - low ) / 2 ) > 0 )
    {
        if(m_Source.m_pBoneSampleArray[index].pRotKeys[low + element].time < time)
        {
            low = low + element;
        }
        else
        {
            high = low + element;
        }
    }
    if(low == -1)
    {
        *pRot = m_Source.m_pBoneSampleArray[index].pRotKeys[0].rot;
        return IE_S_OK;
    }
    if(high == m_Source.m_noSamples)
    {
        *pRot = m_Source.m_pBoneSampleArray[index].pRotKeys[m_Source.m_noSamples - 1].rot;
        return IE_S_OK;
    }

    // first, get the length of the current sample.
    float sample_length;
    sample_length = m_Source.m_pBoneSampleArray[index].pRotKeys[low + 1].time - m_Source.m_pBoneSampleArray[index].pRotKeys[low].time;

    // second, get the time in this interval the quaternion we require is at.
    float current_time_in_sample;
    current_time_in_sample = time - m_Source.m_pBoneSampleArray[index].pRotKeys[low].time;

    // divide, to get the interpolation factor - with a check for dividing by 0.
    float interpolation_factor;
    if(sample_length > 0)
    {
        interpolation_factor = current_time_in_sample/sample_length;
    }
    else
    {
        interpolation_factor = 0;
    }
    // interpolate
    QuatLerp(pRot, &m_Source.m_pBoneSampleArray[index].pRotKeys[low].rot, &m_Source.m_pBoneSampleArray[index].pRotKeys[low + 1].rot,
    interpolation_factor);

    return IE_S_OK;
}

// RECONSTRUCTED: the listing's page for get1PassRotation is missing. It reads
// m_pQ1PassDisplayArray (filled by calculateResultLowPass) as getRotation
// reads the source samples.
ieResult CWarping::get1PassRotation(ieUInt16 index, QUATERNION* pRot, float time)
{
    ieInt16 low = -1;
    ieInt16 high = m_Result.m_noSamples;
    ieInt16 element;
    while(( element = ( high - low ) / 2 ) > 0 )
    {
        if(m_pQ1PassDisplayArray[index].pRotKeys[low + element].time < time)
        {
            low = low + element;
        }
        else
        {
            high = low + element;
        }
    }
    if(low == -1)
    {
        *pRot = m_pQ1PassDisplayArray[index].pRotKeys[0].rot;
        return IE_S_OK;
    }
    if(high == m_Result.m_noSamples)
    {
        *pRot = m_pQ1PassDisplayArray[index].pRotKeys[m_Result.m_noSamples - 1].rot;
        return IE_S_OK;
    }
    float sample_length = m_pQ1PassDisplayArray[index].pRotKeys[low + 1].time - m_pQ1PassDisplayArray[index].pRotKeys[low].time;
    float current_time_in_sample = time - m_pQ1PassDisplayArray[index].pRotKeys[low].time;
    float interpolation_factor = sample_length > 0 ? current_time_in_sample/sample_length : 0;
    QuatLerp(pRot, &m_pQ1PassDisplayArray[index].pRotKeys[low].rot, &m_pQ1PassDisplayArray[index].pRotKeys[low + 1].rot, interpolation_factor);
    return IE_S_OK;
}

// RECONSTRUCTED: getMorphedRotation's page is missing; Example1's case 6 ("the
// time warped animation", 2..6 s) calls it. It reads the quaternions
// fillNonFilteredTimeWarpQDisplayArray (or fillMorphedQDisplayArray) makes, as
// getRotation reads the samples.
ieResult CWarping::getMorphedRotation(ieUInt16 index, QUATERNION* pRot, float time)
{
    ROT_KEY * keys = m_pQDisplayArray[index].pRotKeys;
    ieInt16 low = -1;
    ieInt16 high = m_Result.m_noSamples;
    ieInt16 element;
    while(( element = ( high - low ) / 2 ) > 0 )
    {
        if(keys[low + element].time < time) low = low + element; else high = low + element;
    }
    if(low == -1) { *pRot = keys[0].rot; return IE_S_OK; }
    if(high == m_Result.m_noSamples) { *pRot = keys[m_Result.m_noSamples - 1].rot; return IE_S_OK; }
    float sample_length = keys[low + 1].time - keys[low].time;
    float f = sample_length > 0 ? (time - keys[low].time) / sample_length : 0;
    QuatLerp(pRot, &keys[low].rot, &keys[low + 1].rot, f);
    return IE_S_OK;
}

// RECONSTRUCTED: getLowPassRotation's page is missing; it reads the low-pass
// quaternions fillQSignalArray makes, as getRotation reads the samples.
ieResult CWarping::getLowPassRotation(ieUInt16 boneIndex, QUATERNION & Rot, ieUInt16 lowPassIndex, float time)
{
    QSIGNAL_BONE & s = m_pQLowPassArray[lowPassIndex].SignalBone[boneIndex];
    ieInt16 low = -1;
    ieInt16 high = m_Source.m_noSamples;
    ieInt16 element;
    while(( element = ( high - low ) / 2 ) > 0 )
    {
        if(s.time[low + element] < time) low = low + element; else high = low + element;
    }
    if(low == -1) { Rot = s.pSigQuaternion[0]; return IE_S_OK; }
    if(high == m_Source.m_noSamples) { Rot = s.pSigQuaternion[m_Source.m_noSamples - 1]; return IE_S_OK; }
    float sample_length = s.time[low + 1] - s.time[low];
    float f = sample_length > 0 ? (time - s.time[low]) / sample_length : 0;
    QuatLerp(&Rot, &s.pSigQuaternion[low], &s.pSigQuaternion[low + 1], f);
    return IE_S_OK;
}

// RECONSTRUCTED from Dunn and Parberry (thesis ref. 12), "object to inertial"
// quaternion to Euler; the listing keeps only the last line (bank).
ieResult CWarping::convertToEuler(const QUATERNION & q,
                                 EULER & result )
{
    float sp = -2.0f * ( q.y*q.z - q.w*q.x );
    if ( fabs( sp ) > 0.9999f )
    {
        // looking straight up or down: gimbal lock, bank set to 0 (eq. 6.4)
        result.x = 1.570796f * sp;
        result.y = atan2( -q.x*q.z + q.w*q.y, 0.5f - q.y*q.y - q.z*q.z );
        result.z = 0.0f;
    }
    else
    {
        result.x = asin( sp );
        result.y = atan2( q.x*q.z + q.w*q.y, 0.5f - q.x*q.x - q.y*q.y );
        result.z = atan2(q.x*q.y + q.w*q.z, 0.5f - q.x*q.x - q.z*q.z);
    }

    return IE_S_OK;
}

ieResult CWarping::convertToQuaternion( const EULER & e,
                                       QUATERNION & result )
{
    result.w = ( cos( e.y / 2 ) * cos( e.x / 2 ) * cos( e.z / 2 ) ) + ( sin( e.y / 2 ) * sin( e.x / 2 ) * sin( e.z / 2 ) );
    result.x = ( cos( e.y / 2 ) * sin( e.x / 2 ) * cos( e.z / 2 ) ) + ( sin( e.y / 2 ) * cos( e.x / 2 ) * sin( e.z / 2 ) );
    result.y = ( sin( e.y / 2 ) * cos( e.x / 2 ) * cos( e.z / 2 ) ) - ( cos( e.y / 2 ) * sin( e.x / 2 ) * sin( e.z / 2 ) );
    result.z = ( cos( e.y / 2 ) * cos( e.x / 2 ) * sin( e.z / 2 ) ) - ( sin( e.y / 2 ) * sin( e.x / 2 ) * cos( e.z / 2 ) );

    return IE_S_OK;
}

// RECONSTRUCTED: SampleAnimation's pages are missing. From 6.2 and init: for
// each sample, the time is the warp start plus the sample index over the rate,
// looped into the animation by setTime; every bone's rotation and position is
// read at it. Sample times are stored unlooped (getRotation searches them).
ieResult CWarping::SampleAnimation(CMorphData &data, CEntityComponentRef<Models::IAnimation> &Animation)
{
    float time_between_samples = (float) 1 / data.m_samplingRate;
    for (int j = 0; j < data.m_noSamples; j++)
    {
        float time = m_WarpStartTime + j * time_between_samples;
        setTime(time, Animation);
        Animation->setTime(m_Time);
        for (int i = 0; i < data.m_noBoneTracks; i++)
        {
            Animation->getRotation(i, &data.m_pBoneSampleArray[i].pRotKeys[j].rot);
            data.m_pBoneSampleArray[i].pRotKeys[j].time = time;
            Animation->getPosition(i, &data.m_pBoneSampleArray[i].pPosKeys[j].pos);
            data.m_pBoneSampleArray[i].pPosKeys[j].time = time;
        }
    }
    return IE_S_OK;
}

// CHANGED: calculateLowPass's filter loop body, unchanged, as a function of its
// own so calculateResultLowPass can run one level of it; the three identical
// per-component statements of each branch are written once through LP5.
// Reads go through E(idx), which reports an index past either end
// (the original's branches read past the end on windows under 4 * 2^k + 1 samples).
static void lowPassLevel( CMorphData &data, int k )
{
    float a = 0.375;
    float b = 0.25;
    float c = 0.0625;
    SIGNAL* p_cur_signal = &data.m_pSignalArray[k];
    for( int j = 0; j < data.m_noBoneTracks; j++ )
    {
        SIGNAL_BONE* p_cur_signal_bone = &p_cur_signal->SignalBone[j];
        auto E = [&](int idx) -> EULER & {
            if (idx < 0 || idx >= data.m_noSamples) out_of_bounds("calculateLowPass", idx, data.m_noSamples);
            return p_cur_signal_bone->pSigEuler[idx];
        };
        EULER * out = data.m_pSignalArray[ k + 1 ].SignalBone[j].pSigEuler;
#define LP5(i0, i1, i2, i3, i4)                                                                     \
        out[i].x = c * E(i0).x + b * E(i1).x + a * E(i2).x + b * E(i3).x + c * E(i4).x;             \
        out[i].y = c * E(i0).y + b * E(i1).y + a * E(i2).y + b * E(i3).y + c * E(i4).y;             \
        out[i].z = c * E(i0).z + b * E(i1).z + a * E(i2).z + b * E(i3).z + c * E(i4).z;
        for ( int i = 0; i < data.m_noSamples; i++ )
        {
            bool done = false;
            int d = static_cast<int>( pow( 2.0f, k ) );
            int d2 = static_cast<int>( 2 * pow( 2.0f, k ) );

            // Need to check to ensure that the function is not looking for values using a negative index

            if( ( i < 2 * pow( 2.0f, k ) ) && ( i < pow( 2.0f, k ) ) )
            {
                LP5(0, 0, i, i + d, i + d2)
                done = true;
            }
            else
            {
                if( i < 2 * pow( 2.0f, k ) )
                {
                    if( i + ( 2 * pow( 2.0f, k ) ) > data.m_noSamples - 1 )
                    {
                        LP5(0, i - d, i, i + d, data.m_noSamples - 1)
                        done = true;
                    }
                    else
                    {
                        LP5(0, i - d, i, i + d, i + d2)
                        done = true;
                    }
                }
            }
            // now, need to check that the index is not greater than the number of samples stored
            if( ( ( i + ( pow( 2.0f, k ) ) ) >= data.m_noSamples - 1) && ( ( i + ( 2 * pow( 2.0f, k ) ) ) >= data.m_noSamples ) && done == false )
            {
                LP5(i - d2, i - d, i, data.m_noSamples - 1, data.m_noSamples - 1)
                done = true;
            }
            else
            {
                if ( ( ( i + ( 2 * pow( 2.0f, k ) ) ) >= data.m_noSamples ) && done == false )
                {
                    LP5(i - d2, i - d, i, data.m_noSamples - 1, data.m_noSamples - 1)
                    done = true;
                }
            }
            if ( done == false )
            {
                LP5(i - d2, i - d, i, i + d, i + d2)
            }
            data.m_pSignalArray[ k + 1 ].SignalBone[j].time[i] = data.m_pBoneSampleArray[j].pRotKeys[i].time;
        }
#undef LP5
    }
}

ieResult CWarping::calculateLowPass( CMorphData &data )
{
    // Copies the existing bone sample array into the first signal array.
    for ( int i = 0; i < data.m_noBoneTracks; i++ )
    {
        float previous_bank = 0.0f;
        float previous_pitch = 0.0f;
        float previous_heading = 0.0f;

        // do time copy here.
        for ( int j = 0; j < data.m_noSamples; j++ )
        {
            // converts the original samples to eulers and puts them in the unfiltered signal in the array.
            convertToEuler(data.m_pBoneSampleArray[i].pRotKeys[j].rot, data.m_pSignalArray[0].SignalBone[i].pSigEuler[j]);

            float pitch;
            float heading;
            float bank;

            pitch = data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].x;
            if ( FloatAlmostEquals( pitch , 0.0f , 0.000001f ) )
            {
                pitch = 0.0f;
            }
            if ( j == 0 )
            {
                previous_pitch = pitch;
            }
            else
            {
                if ( fabs( pitch - previous_pitch ) > 5.6f )
                {
                    pitch = - pitch;
                }
            }
            data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].x = pitch;

            heading = data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].y;
            if ( FloatAlmostEquals( heading, 0.0, 0.000001f ) )
            {
                heading = 0.0f;
            }

            if ( j == 0 )
            {
                previous_heading = heading;
            }
            else
            {
                if ( fabs( heading - previous_heading ) > 5.6f )
                {
                    heading = - heading;
                }
            }

            data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].y = heading;

            bank = data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].z;
            if( FloatAlmostEquals( bank, 0.0, 0.00001f ) )
            {
                bank = 0.0f;
            }

            if ( j == 0 )
            {
                previous_bank = bank;
            }
            else
            {
                if ( fabs( bank - previous_bank ) > 5.6f )
                {
                    bank = - bank;
                }
            }
            data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].z = bank;
            data.m_pSignalArray[0].SignalBone[i].time[j] = data.m_pBoneSampleArray[i].pRotKeys[j].time;

            // set pitch
            pitch = data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].x;
            if ( j == 0 )
            {
                previous_pitch = pitch;
            }
            else
            {
                if ( fabs( previous_pitch - pitch ) > 3.14f ) // this is the threshold of the angle to fix up.
                {
                    data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].x = previous_pitch;
                    previous_pitch = pitch;
                }
            }
            // set heading
            heading = data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].y;

            if ( j == 0 )
            {
                previous_heading = heading;
            }
            else
            {
                if ( fabs( previous_heading - heading ) > 3.14f )
                {
                    data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].y = previous_heading;
                    previous_heading = heading;
                }
            }

            bank = data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].z;
            if ( j == 0 )
            {
                previous_bank = bank;
            }
            else
            {
                if ( fabs( previous_bank - bank ) > 3.14f )
                {
                    data.m_pSignalArray[0].SignalBone[i].pSigEuler[j].z = previous_bank;
                    previous_bank = bank;
                }
            }
        }
    }

    for ( int k = 0; k < data.m_noFrequencyBands - 1; k++ )
    {
        lowPassLevel( data, k );
    }
    // Fill the quaternion version of the array only if displaying the low pass bands
    // fillQSignalArray(data);
    eulerBandPass(data);
    return IE_S_OK;
}

ieResult CWarping::eulerBandPass(CMorphData &data)
{
    for(int i = 0; i < data.m_noFrequencyBands - 1; i++)
    {
        for(int j = 0; j < data.m_noBoneTracks; j++)
        {
            for (int k = 0; k < data.m_noSamples; k++)
            {
                // To get the band pass, subtract the lower passes from the higher passes
                data.m_pBandPassArray[i].SignalBone[j].pSigEuler[k].x = data.m_pSignalArray[i].SignalBone[j].pSigEuler[k].x - data.m_pSignalArray[i+1].SignalBone[j].pSigEuler[k].x;
                data.m_pBandPassArray[i].SignalBone[j].pSigEuler[k].y = data.m_pSignalArray[i].SignalBone[j].pSigEuler[k].y - data.m_pSignalArray[i+1].SignalBone[j].pSigEuler[k].y;
                data.m_pBandPassArray[i].SignalBone[j].pSigEuler[k].z = data.m_pSignalArray[i].SignalBone[j].pSigEuler[k].z - data.m_pSignalArray[i+1].SignalBone[j].pSigEuler[k].z;
                // set the time for the sample
                data.m_pBandPassArray[i].SignalBone[j].time[k] = data.m_pSignalArray[0].SignalBone[j].time[k];
            }
        }
    }

    // Copy the lowest low pass band to the band pass array. This is not done above as there is nothing to subtract
    // from it. However, it in itself is a band pass.
    for (int j = 0; j < data.m_noBoneTracks; j++)
    {
        for (int k = 0; k < data.m_noSamples; k++)
        {
            data.m_pBandPassArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].x = data.m_pSignalArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].x;
            data.m_pBandPassArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].y = data.m_pSignalArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].y;
            data.m_pBandPassArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].z = data.m_pSignalArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].z;
        }
    }
    eulerSumPassBands(data);
    return IE_S_OK;
}

ieResult CWarping::eulerSumPassBands(CMorphData &data)
{
    // Create an array to hold the summed band passes in Eulers - later to be
    // converted to quaternions for display.
    m_pEDisplayArray = ieNewDataArray(SIGNAL_BONE, data.m_noBoneTracks);
    for(int j = 0; j < data.m_noBoneTracks; j++)
    {
        m_pEDisplayArray[j].pSigEuler = ieNewDataArray(EULER, data.m_noSamples);
        m_pEDisplayArray[j].time = ieNewDataArray(float, data.m_noSamples);
    }
    for(int j = 0; j < data.m_noBoneTracks; j++)
    {
        for(int k = 0; k < data.m_noSamples; k++)
        {
            for(int i = 0; i < data.m_noFrequencyBands; i++)
            {
                if(i == 0)
                {
                    // if i == 0, we just need to add on the last/lowest pass band.
                    // (the listing scales it by 10 here; kept)
                    m_pEDisplayArray[j].pSigEuler[k].x = data.m_pBandPassArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].x*10;
                    m_pEDisplayArray[j].pSigEuler[k].y = data.m_pBandPassArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].y*10;
                    m_pEDisplayArray[j].pSigEuler[k].z = data.m_pBandPassArray[data.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].z*10;
                    // time
                    m_pEDisplayArray[j].time[k] = data.m_pBandPassArray[0].SignalBone[j].time[k];
                }
                else
                {
                    m_pEDisplayArray[j].pSigEuler[k].x = m_pEDisplayArray[j].pSigEuler[k].x + data.m_pBandPassArray[data.m_noFrequencyBands - 1 - i].SignalBone[j].pSigEuler[k].x;
                    m_pEDisplayArray[j].pSigEuler[k].y = m_pEDisplayArray[j].pSigEuler[k].y + data.m_pBandPassArray[data.m_noFrequencyBands - 1 - i].SignalBone[j].pSigEuler[k].y;
                    m_pEDisplayArray[j].pSigEuler[k].z = m_pEDisplayArray[j].pSigEuler[k].z + data.m_pBandPassArray[data.m_noFrequencyBands - 1 - i].SignalBone[j].pSigEuler[k].z;
                }
            }
        }
    }
    fillQDisplayArray(data);
    return IE_S_OK;
}

ieResult CWarping::fillQDisplayArray(CMorphData &data)
{
    // Set up an array to hold the quaternions. A 2D array, Bones * Samples
    m_pQDisplayArray = ieNewDataArray(BONE_SAMPLES, data.m_noBoneTracks);
    for(int j = 0; j < data.m_noBoneTracks; j++)
    {
        m_pQDisplayArray[j].pRotKeys = ieNewDataArray(ROT_KEY, data.m_noSamples);
    }
    for(int j = 0; j < data.m_noBoneTracks; j++)
    {
        for (int k = 0; k < data.m_noSamples; k++)
        {
            convertToQuaternion( m_pEDisplayArray[j].pSigEuler[k] , m_pQDisplayArray[j].pRotKeys[k].rot );
            m_pQDisplayArray[j].pRotKeys[k].time = m_pEDisplayArray[j].time[k];
        }
    }
    return IE_S_OK;
}

ieResult CWarping::fillQSignalArray(CMorphData &data)
{
    // Create the QLowPass array - used to hold quaternions to run the low pass display from
    m_pQLowPassArray = ieNewArray(QSIGNAL, ( data.m_noFrequencyBands + 1 ) );
    for ( int i = 0; i < data.m_noFrequencyBands; i++ )
    {
        m_pQLowPassArray[i].SignalBone = ieNewArray(QSIGNAL_BONE, data.m_noBoneTracks );
    }
    for ( int i = 0; i < data.m_noFrequencyBands; i++ )
    {
        for (int j = 0; j < data.m_noBoneTracks; j++ )
        {
            m_pQLowPassArray[i].SignalBone[j].pSigQuaternion = ieNewArray(QUATERNION, data.m_noSamples);
            m_pQLowPassArray[i].SignalBone[j].time = ieNewArray(float,data.m_noSamples);
        }
    }
    // Convert the euler low pass bands to quaternions and store in m_pQLowPassArray
    for (int i = 0; i < data.m_noFrequencyBands; i++)
    {
        for (int j = 0; j < data.m_noBoneTracks; j++)
        {
            for(int k = 0; k < data.m_noSamples; k++ )
            {
                convertToQuaternion( data.m_pSignalArray[i].SignalBone[j].pSigEuler[k], m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k] );
                m_pQLowPassArray[i].SignalBone[j].time[k] = data.m_pSignalArray[i].SignalBone[j].time[k];
            }
        }
    }
    // Need to dot product the quaternions to remove stray rotations.
    float result;
    for (int i = 0; i <data.m_noFrequencyBands; i++ )
    {
        for ( int j = 0; j < data.m_noBoneTracks; j++ )
        {
            for (int k = 1; k < data.m_noSamples; k++ )
            {
                result = QuatDotProduct(&m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k], &m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k-1]);
                if ( result < 1 )
                {
                    // need to negate the quaternion
                    m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].w = -m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].w;
                    m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].x = -m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].x;
                    m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].y = -m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].y;
                    m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].z = -m_pQLowPassArray[i].SignalBone[j].pSigQuaternion[k].z;
                }
            }
        }
    }
    return IE_S_OK;
}

ieResult CWarping::convertAnimToEulers(CMorphData &anim)
{
    for ( int i = 0; i < anim.m_noBoneTracks; i++ )
    {
        // need to know the angles of the previous sample to be able to detect if a rotation
        // close to 2 pi has occurred, as this will cause a flip.
        float previous_bank = 0.0f;
        float previous_pitch = 0.0f;
        float previous_heading = 0.0f;

        // do time copy here.
        for ( int j = 0; j < anim.m_noSamples; j++ )
        {
            anim.m_pBandPassArray[0].SignalBone[i].time[j] = anim.m_pBoneSampleArray[i].pRotKeys[j].time;
            // converts the original samples to eulers and puts them in the unfiltered signal in the array.
            convertToEuler(anim.m_pBoneSampleArray[i].pRotKeys[j].rot, anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j]);

            float pitch;
            float heading;
            float bank;

            pitch = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].x;
            // if pitch is within 0.01 of 0.0 then return true.
            if ( FloatAlmostEquals( pitch , 0.0f , 0.000001f ) )
            {
                pitch = 0.0f;
            }
            if ( j == 0 )
            {
                previous_pitch = pitch;
            }
            else
            {
                if ( fabs( pitch - previous_pitch ) > 1.65f )
                {
                    pitch = - pitch;
                }
            }

            anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].x = pitch;

            heading = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].y;
            if ( FloatAlmostEquals( heading, 0.0, 0.000001f ) )
            {
                heading = 0.0f;
            }

            if ( j == 0 )
            {
                previous_heading = heading;
            }
            else
            {
                if ( fabs( heading - previous_heading ) > 1.65f )
                {
                    heading = - heading;
                }
            }

            anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].y = heading;

            bank = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].z;
            if( FloatAlmostEquals( bank, 0.0, 0.000001f ) )
            {
                bank = 0.0f;
            }

            if ( j == 0 )
            {
                previous_bank = bank;
            }
            else
            {
                if ( fabs( bank - previous_bank ) > 1.65f )
                {
                    bank = - bank;
                }
            }

            anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].z = bank;

            // set pitch
            pitch = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].x;
            if ( j == 0 )
            {
                previous_pitch = pitch;
            }
            else
            {
                previous_pitch = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j-1].x;
                // If the difference between 2 points is greater than 180 degrees, this is too big of a rotation.
                // for one frame. So, find the difference between the current frame and the last frame
                // and add this difference to the current frame, making it the same as the last frame.
                // record this difference for later, and record that the value has been modified.

                if ( fabs( previous_pitch - pitch ) > 1.65f ) // this is the threshold of the angle to fix up.
                {
                    anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].x = previous_pitch;
                    previous_pitch = pitch;
                }
            }

            // if the angle is less than 5 x E-6 set it to 0 - angle is too small, ends up as noise.
            if( ( anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].x < 0.000005 )
                && ( anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].x > -0.000005 ) )
            {
                anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].x = 0.000f;
            }
            // set heading
            heading = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].y;

            if ( j == 0 )
            {
                previous_heading = heading;
            }
            else
            {
                previous_heading = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j-1].y;
                if ( fabs( previous_heading - heading ) > 1.65f )
                {
                    anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].y = previous_heading;
                    previous_heading = heading;
                }
            }
            // if the angle is less than 5 x E-6 set it to 0 - angle is too small, ends up as noise.
            if( ( anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].y < 0.000005 )
                && ( anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].y > -0.000005 ) )
            {
                anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].y = 0.000f;
            }
            // set bank
            bank = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].z;
            if ( j == 0 )
            {
                previous_bank = bank;
            }
            else
            {
                previous_bank = anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j-1].z;
                if ( fabs( previous_bank - bank ) > 1.65f )
                {
                    anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].z = previous_bank;
                    // (page break in the listing: read as inside the if, like pitch and heading)
                    previous_bank = bank;
                }
            }
            // if the angle is less than 5 x E-6 set it to 0 - angle is too small, ends up as noise.
            if( ( anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].z < 0.000005 )
                && ( anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].z > -0.000005 ) )
            {
                anim.m_pBandPassArray[0].SignalBone[i].pSigEuler[j].z = 0.000f;
            }
        }
    }

    // need to remove any z axis rotation from the thighs - this rotation is only introduced to counteract
    // the roation in the pelvis - which has been squashed in the conversion.
    // also need to fix the Z rotation on the pelvis, if left open the legs will circulate around
    // the vertical axis
    // CHANGED: only for skeletons that have bones 21 and 28 (the original's had 35);
    // on smaller ones the original writes past the end of the bone array.
    if ( anim.m_noBoneTracks > 28 )
    {
        for( int j = 0; j < anim.m_noSamples; j++ )
        {
            // the more the pelvis z deviates from its average z rotation of 1.57... the more the
            // thighs deviate to compensate, by a scale of 2 in the opposite direction.
            float deviation;
            deviation = 1.571153f - anim.m_pBandPassArray[0].SignalBone[1].pSigEuler[j].z;
            anim.m_pBandPassArray[0].SignalBone[21].pSigEuler[j].z = 3.14159265f + ( 1 * deviation );//EWSPelvis.z;
            anim.m_pBandPassArray[0].SignalBone[28].pSigEuler[j].z = 3.14159265f + ( 1 * deviation );//EWSPelvis.z;
        }
    }

    // need to set the number of frequency bands to 1
    anim.m_noFrequencyBands = 1;

    return IE_S_OK;
}

////////////////////////////////////////////////////////////////////////////////
//
// CWarping::eulerSumMorphed
//
//     Takes the seperately timewarped euler signals and recombines them to form 1 euler
//     signal.
//
////////////////////////////////////////////////////////////////////////////////

ieResult CWarping::eulerSumMorphed()
{
    // Create an array to hold the summed band passes in Eulers - later to be
    // converted to quaternions for display.
    m_pEDisplayArray = ieNewDataArray(SIGNAL_BONE, m_Result.m_noBoneTracks);
    for(int j = 0; j < m_Result.m_noBoneTracks; j++)
    {
        m_pEDisplayArray[j].pSigEuler = ieNewDataArray(EULER, m_Result.m_noSamples);
        m_pEDisplayArray[j].time = ieNewDataArray(float, m_Result.m_noSamples);
    }

    for(int j = 0; j < m_Result.m_noBoneTracks; j++)
    {
        for(int k = 0; k < m_Result.m_noSamples; k++)
        {
            for(int i = 0; i < m_Result.m_noFrequencyBands; i++)
            {
                if(i == 0)
                {
                    // if i == 0, we just need to add on the last/lowest pass band.
                    m_pEDisplayArray[j].pSigEuler[k].x = m_Result.m_pBandPassArray[m_Result.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].x;
                    m_pEDisplayArray[j].pSigEuler[k].y = m_Result.m_pBandPassArray[m_Result.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].y;
                    m_pEDisplayArray[j].pSigEuler[k].z = m_Result.m_pBandPassArray[m_Result.m_noFrequencyBands - 1].SignalBone[j].pSigEuler[k].z;
                    // time
                    m_pEDisplayArray[j].time[k] = m_Result.m_pBandPassArray[0].SignalBone[j].time[k];
                }
                else
                {
                    m_pEDisplayArray[j].pSigEuler[k].x = m_pEDisplayArray[j].pSigEuler[k].x + m_Result.m_pBandPassArray[m_Result.m_noFrequencyBands - 1 - i].SignalBone[j].pSigEuler[k].x;
                    m_pEDisplayArray[j].pSigEuler[k].y = m_pEDisplayArray[j].pSigEuler[k].y + m_Result.m_pBandPassArray[m_Result.m_noFrequencyBands - 1 - i].SignalBone[j].pSigEuler[k].y;
                    m_pEDisplayArray[j].pSigEuler[k].z = m_pEDisplayArray[j].pSigEuler[k].z + m_Result.m_pBandPassArray[m_Result.m_noFrequencyBands - 1 - i].SignalBone[j].pSigEuler[k].z;
                }
            }
        }
    }
    fillMorphedQDisplayArray();
    return IE_S_OK;
}

////////////////////////////////////////////////////////////////////////////////
//
// CWarping::fillMorphedQDisplayArray
//          Takes the added up band pass signal which is in eulers and converts it to
//          a quaternion signal, suitable for the engine to display on screen.
//
////////////////////////////////////////////////////////////////////////////////
ieResult CWarping::fillMorphedQDisplayArray()
{
    // Set up an array to hold the quaternions. A 2D array, Bones * Samples
    m_pQDisplayArray = ieNewDataArray(BONE_SAMPLES, m_Result.m_noBoneTracks);
    for(int j = 0; j < m_Result.m_noBoneTracks; j++)
    {
        m_pQDisplayArray[j].pRotKeys = ieNewDataArray(ROT_KEY, m_Result.m_noSamples);
    }

    for(int j = 0; j < m_Result.m_noBoneTracks; j++)
    {
        for (int k = 0; k < m_Result.m_noSamples; k++)
        {
            convertToQuaternion( m_pEDisplayArray[j].pSigEuler[k] , m_pQDisplayArray[j].pRotKeys[k].rot );
            m_pQDisplayArray[j].pRotKeys[k].time = m_pEDisplayArray[j].time[k];
        }
    }

    return IE_S_OK;
}

ieResult CWarping::fillNonFilteredTimeWarpQDisplayArray()
{
    // Set up an array to hold the quaternions. A 2D array, Bones * Samples
    m_pQDisplayArray = ieNewDataArray(BONE_SAMPLES, m_Result.m_noBoneTracks);
    for(int j = 0; j < m_Result.m_noBoneTracks; j++)
    {
        m_pQDisplayArray[j].pRotKeys = ieNewDataArray(ROT_KEY, m_Result.m_noSamples);
    }

    // convert the euler signals to quaternions and store them in the m_pQDisplayArray
    for(int j = 0; j < m_Result.m_noBoneTracks; j++)
    {
        for (int k = 0; k < m_Result.m_noSamples; k++)
        {
            convertToQuaternion( m_Result.m_pBandPassArray[0].SignalBone[j].pSigEuler[k] , m_pQDisplayArray[j].pRotKeys[k].rot );
            m_pQDisplayArray[j].pRotKeys[k].time = m_Result.m_pBandPassArray[0].SignalBone[j].time[k];
        }
    }

    return IE_S_OK;
}

// RECONSTRUCTED: calculateResultLowPass is called in init ("use this function
// if the output is noisy") but its pages are missing. Read as one level of
// calculateLowPass's filter run over the shifted result (m_pBandPassArray[0]),
// converted to quaternions in m_pQ1PassDisplayArray, which get1PassRotation
// reads ("1 pass": one low pass).
ieResult CWarping::calculateResultLowPass(CMorphData &data)
{
    for ( int j = 0; j < data.m_noBoneTracks; j++ )
    {
        for ( int i = 0; i < data.m_noSamples; i++ )
        {
            data.m_pSignalArray[0].SignalBone[j].pSigEuler[i] = data.m_pBandPassArray[0].SignalBone[j].pSigEuler[i];
            data.m_pSignalArray[0].SignalBone[j].time[i] = data.m_pBandPassArray[0].SignalBone[j].time[i];
            data.m_pBoneSampleArray[j].pRotKeys[i].time = data.m_pBandPassArray[0].SignalBone[j].time[i];
        }
    }
    lowPassLevel( data, 0 );
    m_pQ1PassDisplayArray = ieNewDataArray(BONE_SAMPLES, data.m_noBoneTracks);
    for ( int j = 0; j < data.m_noBoneTracks; j++ )
    {
        m_pQ1PassDisplayArray[j].pRotKeys = ieNewDataArray(ROT_KEY, data.m_noSamples);
        for ( int k = 0; k < data.m_noSamples; k++ )
        {
            convertToQuaternion( data.m_pSignalArray[1].SignalBone[j].pSigEuler[k], m_pQ1PassDisplayArray[j].pRotKeys[k].rot );
            m_pQ1PassDisplayArray[j].pRotKeys[k].time = data.m_pSignalArray[1].SignalBone[j].time[k];
        }
    }
    return IE_S_OK;
}

ieResult CWarping::getBlendedWarp(float walk1, float blend1, float warp, float blend2,
                                CEntityComponentRef<Models::IAnimation> &Animation )
{
    // Make an array to hold the quaternions of the animation to display on screen.
    // Calculate the size of the array.
    float length = Animation->getLength();
    int size_of_quat_array;
    size_of_quat_array = (int)( length * m_Result.m_samplingRate );
    // CHANGED: one entry more; the float loop below can run (int)(length * rate) + 1 times.
    m_BlendedWarpSize = size_of_quat_array + 1;

    // Set up an array to hold the quaternions. A 2D array, Bones * Samples
    m_pQBlendedWarpDisplayArray = ieNewDataArray(BONE_SAMPLES, m_Result.m_noBoneTracks);
    for(int p = 0; p < m_Result.m_noBoneTracks; p++)
    {
        m_pQBlendedWarpDisplayArray[p].pRotKeys = ieNewDataArray(ROT_KEY, m_BlendedWarpSize);
    }

    float time_between_samples;
    time_between_samples = (float) 1/m_Result.m_samplingRate;
    int j = 0;
    // This fills up the quaternion rotation array
    for (int i = 0; i < m_Result.m_noBoneTracks; i++)
    {
        // writes the sampled info for each bone to the bone sample array.
        float time = 0.0f;
        // reset j
        j = 0;
        for (time = 0; time < length ; time = time + time_between_samples)
        {
            if ( j >= m_BlendedWarpSize ) out_of_bounds("getBlendedWarp", j, m_BlendedWarpSize); // CHANGED: guard
            // when time is less than walk1, pull the rotations from the original
            // walk animation.
            if ( time < walk1 )
            {
                getRotation(i, &m_pQBlendedWarpDisplayArray[i].pRotKeys[j].rot, time);
                m_pQBlendedWarpDisplayArray[i].pRotKeys[j].time = time;
            }
            else
            {
                // when time is less than blend 1, pull the rotations from a blend of the
                // original walk and the warped walk.
                if ( time < blend1 )
                {
                    QUATERNION walkQuat;
                    QUATERNION warpedQuat;

                    // get the quaternion from the walk
                    Animation->setTime(time);
                    Animation->getRotation(i, &walkQuat);

                    // get the quaternion from the warp
                    get1PassRotation(i, &warpedQuat, time);

                    // the interpolation factor needs to ramp up as the time goes from the
                    // start of the blend segment to the start of the warped segment
                    float interpolationFactor;
                    interpolationFactor = ( ( time - walk1 ) / ( blend1 - walk1 ) );
                    // Lerp the 2 quaternions
                    QuatLerp(&m_pQBlendedWarpDisplayArray[i].pRotKeys[j].rot, &walkQuat, &warpedQuat, interpolationFactor);
                    m_pQBlendedWarpDisplayArray[i].pRotKeys[j].time = time;
                }
                else
                {
                    // when the time is less than warp - pull the quaternions from the warped animation
                    if( time < warp )
                    {
                        get1PassRotation(i, &m_pQBlendedWarpDisplayArray[i].pRotKeys[j].rot, time);
                        m_pQBlendedWarpDisplayArray[i].pRotKeys[j].time = time;
                    }
                    else
                    {
                        // if the time is less than blend 2, pull the quaternions from a lerp of the
                        // walk and the warped animations
                        if ( time < blend2 )
                        {
                            QUATERNION walkQuat;
                            QUATERNION warpedQuat;

                            // get the quaternion from the walk
                            Animation->setTime(time);
                            Animation->getRotation(i, &walkQuat);

                            // get the quaternion from the warp
                            get1PassRotation(i, &warpedQuat, time);
                            // the interpolation factor needs to ramp up as the time goes from the
                            // start of the blend segment to the start of the warped segment
                            float interpolationFactor;
                            interpolationFactor = 1.0f - ( ( time - warp ) / ( blend2 - warp ) );
                            // Lerp the 2 quaternions
                            QuatLerp(&m_pQBlendedWarpDisplayArray[i].pRotKeys[j].rot, &walkQuat, &warpedQuat, interpolationFactor);
                            m_pQBlendedWarpDisplayArray[i].pRotKeys[j].time = time;
                        }
                        else
                        {
                            Animation->setTime(time);
                            Animation->getRotation(i, &m_pQBlendedWarpDisplayArray[i].pRotKeys[j].rot );
                            m_pQBlendedWarpDisplayArray[i].pRotKeys[j].time = time;
                        }
                    }
                }
            }
            j++;
        }
    }
    // CHANGED: remember how many entries were written, for the guarded reads.
    m_BlendedWarpSize = j;
    return IE_S_OK;
}

ieResult CWarping::getBlendedWarpRotation(ieUInt16 boneIndex,
    QUATERNION & Rot,
    float time)
{
    // CHANGED: every read of the table is checked against what getBlendedWarp wrote.
    auto K = [&](int idx) -> ROT_KEY & {
        if (idx < 0 || idx >= m_BlendedWarpSize) out_of_bounds("getBlendedWarpRotation", idx, m_BlendedWarpSize);
        return m_pQBlendedWarpDisplayArray[boneIndex].pRotKeys[idx];
    };
    // binary search to get the correct samples for interpolation.
    ieInt16 low = -1;
    ieInt16 high = m_Source.m_noSamples;
    ieInt16 element;
    while(( element = ( high - low ) / 2 ) > 0 )
    {
        if( K(low + element).time < time )
        {
            low = low + element;
        }
        else
        {
            high = low + element;
        }
    }

    if(low == -1)
    {
        Rot = K(0).rot;
    }
    if(high == m_Source.m_noSamples)
    {
        Rot = K(0).rot; // MAY WANT TO CHANGE THIS
    }

    // first, get the length of the current sample.
    float sample_length;

    sample_length = K(low + 1).time - K(low).time;

    // second, get the time in this interval the quaternion we require is at.
    float current_time_in_sample;
    current_time_in_sample = time - K(low).time;

    // divide, to get the interpolation factor - with a check for dividing by 0.
    float interpolation_factor;
    if(sample_length > 0)
    {
        interpolation_factor = current_time_in_sample/sample_length;
    }
    else
    {
        interpolation_factor = 0;
    }

    // interpolate
    QuatLerp(& Rot, &K(low).rot, &K(low + 1).rot, interpolation_factor);
    return IE_S_OK;
}

ieResult CWarping::WarpAnimPose()
{
    float averageX;
    float averageY;
    float averageZ;

    float shiftX;
    float shiftY;
    float shiftZ;

    // Find the average value of each (XYZ) animation signal
    for(int j = 0; j < m_Source.m_noBoneTracks; j++ )
    {
        averageX = 0;
        averageY = 0;
        averageZ = 0;

        shiftX = 0;
        shiftY = 0;
        shiftZ = 0;

        for( int i = 0; i < m_Source.m_noSamples; i++ )
        {
            // Get the total of all the values in each XY and Z component of each signal.
            averageX = averageX + m_Source.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].x;
            averageY = averageY + m_Source.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].y;
            averageZ = averageZ + m_Source.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].z;
        }
        // Divide the totals by the number of points to get the average.
        averageX = averageX/m_Source.m_noSamples;
        averageY = averageY/m_Source.m_noSamples;
        averageZ = averageZ/m_Source.m_noSamples;
        // The distance the signal must be shifted is the distance between the average value and the
        // value of the pose (m_BlendedAnim) points.
        shiftX = m_BlendedAnim.m_pBandPassArray[0].SignalBone[j].pSigEuler[0].x - averageX;
        shiftY = m_BlendedAnim.m_pBandPassArray[0].SignalBone[j].pSigEuler[0].y - averageY;
        shiftZ = m_BlendedAnim.m_pBandPassArray[0].SignalBone[j].pSigEuler[0].z - averageZ;

        // Perform the shift here, putting the result in the CMorphData m_Result object.
        for( int i = 0; i < m_Source.m_noSamples; i++ )
        {
            m_Result.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].x = m_Source.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].x + shiftX;
            m_Result.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].y = m_Source.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].y + shiftY;
            m_Result.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].z = m_Source.m_pBandPassArray[0].SignalBone[j].pSigEuler[i].z + shiftZ;

            m_Result.m_pBandPassArray[0].SignalBone[j].time[i] = m_Source.m_pBandPassArray[0].SignalBone[j].time[i];
        }
    }
    return IE_S_OK;
}

} //namespace IE
