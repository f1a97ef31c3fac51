// graph.cpp, as in the thesis's appendix B: CSederberg. Changes needed to
// compile or to remove undefined behaviour are marked CHANGED; code rebuilt
// from a missing page is marked RECONSTRUCTED and listed in ../RECONSTRUCTION.md.
// CHANGED: <ieCore/Memory.h> and <ieMaths/MathsUtility.h> -> the stand-in (via common.h).
#include "graph.h"

#include <climits>

namespace IE
{
std::ostringstream gridInfo;

namespace
{
// CHANGED: the original converts doubles to int where the value can be out of
// range (pow(10, count) for count >= 10), which is undefined behaviour in C++.
// This gives what the original's x86 build gave: the "integer indefinite"
// value INT_MIN.
int toInt(double v)
{
    if( !( v > (double)INT_MIN - 1.0 && v < (double)INT_MAX + 1.0 ) )
    {
        return INT_MIN;
    }
    return (int)v;
}

// CHANGED: checked reads of the across and down arrays (the original reads
// past their ends on some paths; see RECONSTRUCTION.md).
MYPOINT& at(MYPOINT * p, int i, int n, const char * where)
{
    if( i < 0 || i >= n ) out_of_bounds(where, i, n);
    return p[i];
}
MYPOINT& at(std::vector<MYPOINT> &v, int i, const char * where)
{
    if( i < 0 || i >= (int)v.size() ) out_of_bounds(where, i, (long)v.size());
    return v[i];
}
}

//
// CSederberg::CSederberg
// Takes 2 corresponding signals and time warps them so they synchronize as best
// as possible. Takes in 2 CMorphData objects, and places the result in a third
// CMorphData object.
//
CSederberg::CSederberg(CMorphData &a, CMorphData &b, CMorphData &result, float morphStartTime, float morphEndTime)
// CHANGED: pointers initialised.
:   m_pAcross(0), m_pDown(0), m_pGridPath(0), m_pGridEnd(0), m_pNewPathNode(0)
{
    // Initialize some member variables
    m_WarpStartTime = morphStartTime;
    m_WarpEndTime = morphEndTime;

    m_NoAcrossPoints = b.m_noSamples;
    m_NoDownPoints = a.m_noSamples;

    // for each frequency band
    for (int i = 0; i < a.m_noFrequencyBands; i++)
    {
        // for each euler component
        for ( int XYZ = 0; XYZ < 3; XYZ++ )
        {
            // for each bone
            for (int j = 0; j < a.m_noBoneTracks; j++ )
            {
                // make an array of points for across the top of the grid...
                m_pAcross = new MYPOINT[m_NoAcrossPoints];
                // and down the side of the grid
                m_pDown = new MYPOINT[m_NoDownPoints];

                // copy one signal to the array across the top of the grid
                for (int k = 0; k < a.m_noSamples; k++ )
                {
                    if( XYZ == 0 )
                    {
                        m_pDown[k].x = a.m_pBandPassArray[i].SignalBone[j].time[k];
                        m_pDown[k].y = a.m_pBandPassArray[i].SignalBone[j].pSigEuler[k].x;
                    }
                    if ( XYZ == 1 )
                    {
                        m_pDown[k].x = a.m_pBandPassArray[i].SignalBone[j].time[k];
                        m_pDown[k].y = a.m_pBandPassArray[i].SignalBone[j].pSigEuler[k].y;
                    }
                    if ( XYZ == 2 )
                    {
                        m_pDown[k].x = a.m_pBandPassArray[i].SignalBone[j].time[k];
                        m_pDown[k].y = a.m_pBandPassArray[i].SignalBone[j].pSigEuler[k].z;
                    }
                }

                // and the other to the array down the side of the grid
                for (int l = 0; l < m_NoAcrossPoints; l++)
                {
                    if ( XYZ == 0 )
                    {
                        m_pAcross[l].x = b.m_pBandPassArray[i].SignalBone[j].time[l];
                        m_pAcross[l].y = b.m_pBandPassArray[i].SignalBone[j].pSigEuler[l].x;
                    }
                    if ( XYZ == 1 )
                    {
                        m_pAcross[l].x = b.m_pBandPassArray[i].SignalBone[j].time[l];
                        m_pAcross[l].y = b.m_pBandPassArray[i].SignalBone[j].pSigEuler[l].y;
                    }
                    if ( XYZ == 2 )
                    {
                        m_pAcross[l].x = b.m_pBandPassArray[i].SignalBone[j].time[l];
                        m_pAcross[l].y = b.m_pBandPassArray[i].SignalBone[j].pSigEuler[l].z;
                    }
                }

                // start creating the grid here
                m_pGridEnd = new PATH();   // CHANGED: value-initialised (PATH() not PATH)
                m_pGridEnd->pNextNode = 0;
                // create the first node on the grid
                m_pGridPath = new PATH();  // CHANGED: value-initialised
                m_pGridPath->north = false; // a non binary value;
                m_pGridPath->west = false;
                m_pGridPath->cost = 0.0f;
                m_pGridPath->coordinates.x = -1;
                m_pGridPath->coordinates.y = -1;
                m_pGridPath->pNextNode = m_pGridEnd;
                findOptimalPath();
                // m_vPathResult holds the merged signals.

                // copy the new timewarped signal to the result CMorphData object.
                for(int m = 0; m < a.m_noSamples; m++)
                {
                    // CHANGED: checked: the result can be shorter than the signal.
                    result.m_pBandPassArray[i].SignalBone[j].time[m] = at(m_vPathResult, m, "CSederberg m_vPathResult").x;
                    if( XYZ == 0 )
                    {
                        result.m_pBandPassArray[i].SignalBone[j].pSigEuler[m].x = ( m_vPathResult[m].y );
                    }
                    if( XYZ == 1 )
                    {
                        result.m_pBandPassArray[i].SignalBone[j].pSigEuler[m].y = ( m_vPathResult[m].y );
                    }
                    if( XYZ == 2 )
                    {
                        result.m_pBandPassArray[i].SignalBone[j].pSigEuler[m].z = ( m_vPathResult[m].y );
                    }
                }
                // delete the across and down arrays
                delete[] m_pAcross;
                m_pAcross = 0;
                delete[] m_pDown;
                m_pDown = 0;
                // delete the start and end nodes of the grid
                delete m_pGridEnd;
                m_pGridEnd = 0;
                delete[] m_pNewPathNode;
                m_pNewPathNode = 0;
                delete m_pGridPath;
                m_pGridPath = 0;
            }
        }
    }
    // reassign the time values to force the timewarp.
    timeReassignment(a, result);
}

// ADDED for the bridge.
CSederberg::CSederberg()
:   m_AcrossSize(0), m_DownSize(0), m_pAcross(0), m_pDown(0), m_NoAcrossPoints(0), m_NoDownPoints(0),
    m_WarpStartTime(0.0f), m_WarpEndTime(0.0f), m_pGridPath(0), m_pGridEnd(0), m_pNewPathNode(0)
{}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::crossProduct
//     Takes 2 points and returns their cross product
//
////////////////////////////////////////////////////////////////////////////////

float CSederberg::crossProduct(MYPOINT a, MYPOINT b)
{
    return ( a.x * b.y ) - ( b.x * a.y );
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::dotProduct
//     Takes 2 points and returns their dot product
//
////////////////////////////////////////////////////////////////////////////////
float CSederberg::dotProduct(MYPOINT a, MYPOINT b)
{
    return ( a.x * b.x ) + ( a.y * b.y );
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::calculateWork
//     Calculates the work at a node on the grid.
//
// Several branches test coordinates.x == m_NoAcrossPoints or .y ==
// m_NoDownPoints, which no node has (coordinates run to size - 1): they are
// dead, and kept as they are.
//
////////////////////////////////////////////////////////////////////////////////
float CSederberg::calculateWork(PATH * node)
{
    // These weights give a ratio of the 2 cost components - bending and stretching.
    // they can be altered to give different timewarping results.
    float bendWeight = 5.0f;
    float stretchWeight = 1.0f;

    // firstly, check if the coordinates of the point are 0,0, if so, return 0 for the work.
    if( ( node->coordinates.x == 0 ) && ( node->coordinates.y == 0 ) )
    {
        return 2.0f;
    }

    // check both other corners and set their cost to be higher than the nodes north and west of them
    if( ( node->coordinates.x == 0 ) && ( node->coordinates.y == ( m_NoDownPoints - 1 ) ) )
    {
        PATH * temp;
        temp = findNode(0, m_NoDownPoints - 2 );
        return temp->cost * 1.1;
    }

    if( ( node->coordinates.x == ( m_NoAcrossPoints - 1 ) ) && ( node->coordinates.y == 0 ) )
    {
        // should not be able to access this node as it is on the upper right corner.
        return node->pParent->cost * 1.1;
    }

    // if i is 0, point is on the j axis, work is 1 dimensional
    if ( ( node->coordinates.x == 0 ) && ( node->coordinates.y < ( m_NoDownPoints - 1 ) ) )
    {
        // stretching work is between this node and its parent.
        if (node->coordinates.y == 1 )
        {
            node->north = true;
            node->west = false;
            PATH * stretchingPoint;
            stretchingPoint = findNode(0,0);
            return ( stretchingWork(node->I, node->J, stretchingPoint->I, stretchingPoint->J) * stretchWeight )
                + stretchingPoint->cost;
        }
        node->north = true;
        node->west = false;
        PATH * bendingPoint;
        PATH * stretchingPoint;

        bendingPoint = findNode(0, node->coordinates.y - 2);
        stretchingPoint = findNode(0,node->coordinates.y - 1);
        return ( ( stretchingWork(node->I, node->J, stretchingPoint->I, stretchingPoint->J) * stretchWeight ) +
                ( bendingWork2(node->I, stretchingPoint->I, bendingPoint->I, node->J, stretchingPoint->J, bendingPoint->J) * bendWeight )
            + stretchingPoint->cost );//
    }

    // if j is 0, point is on the 1 axis, work is 1 dimensional
    if ( ( node->coordinates.y == 0 ) && ( node->coordinates.x < ( m_NoAcrossPoints - 1 ) ) )
    {
        // stretching work is between this node and its parent.
        if (node->coordinates.x == 1 )
        {
            node->north = false;
            node->west = true;
            return ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight )
                + node->pParent->cost;
        }
        node->north = false;
        node->west = true;
        return ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, node->pParent->pParent->I, node->J, node->pParent->J, node->pParent->pParent->J) * bendWeight )
            + node->pParent->cost;
    }

    // if the point is 1,1, there is no bending, only stretching.
    if( ( node->coordinates.x == 1 ) && ( node->coordinates.y == 1 ) )
    {
        node->north = true;
        node->west = true;
        PATH * stretchingPoint;
        stretchingPoint = findNode(0,0);
        return ( stretchingWork(node->I, node->J, stretchingPoint->I, stretchingPoint->J) * stretchWeight )
            + stretchingPoint->cost;
    }

    // if the point is (2,2) there is no vertical or horizontal bending
    if ( ( node->coordinates.x == 2 ) && ( node->coordinates.y == 2 ) )
    {
        PATH * bendingPoint;
        PATH * diagonalPoint;

        float upDiagonal;
        float diagonalDiagonal;
        float acrossDiagonal;

        bendingPoint = findNode(0,0);
        diagonalPoint = findNode(1,1);

        upDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->pNextNode->I, diagonalPoint->pNextNode->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->pNextNode->I, bendingPoint->pNextNode->I, node->J, diagonalPoint->pNextNode->J, bendingPoint->pNextNode->J) * bendWeight )
            + diagonalPoint->pNextNode->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->I, node->J, diagonalPoint->J, bendingPoint->J) * bendWeight )
            + diagonalPoint->cost;
        acrossDiagonal = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, diagonalPoint->pParent->I, node->J, node->pParent->J, diagonalPoint->pParent->J) * bendWeight )
            + node->pParent->cost;

        float min;
        min = upDiagonal;
        node->north = true;
        node->west = false;
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( acrossDiagonal < min )
        {
            node->north = false;
            node->west = true;
            min = acrossDiagonal;
        }
        return min;
    }

    // if the point is (m_NoAcrossPoints, 1) then just calculate the diagonal
    if( ( node->coordinates.x == m_NoAcrossPoints ) && ( node->coordinates.y == 1 ) )
    {
        PATH * pDiagonal;

        pDiagonal = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 1 );

        node->north = true;
        node->west = true;
        return ( stretchingWork(node->I, node->J, pDiagonal->I, pDiagonal->J) * stretchWeight ) +
            ( bendingWork2(node->I, pDiagonal->I, pDiagonal->pParent->I, node->J, pDiagonal->J, pDiagonal->pParent->J) *
            bendWeight )
            + pDiagonal->cost;
    }

    // if the point is (1, m_NoDownPoints) then just calculate the diagonal
    if ( ( node->coordinates.x == 1 ) && ( node->coordinates.y == m_NoDownPoints ) )
    {
        PATH * pDiagonal;
        PATH * pBendingPoint;

        pDiagonal = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 1);
        pBendingPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 2);

        node->north = true;
        node->west = true;
        return ( stretchingWork(node->I, node->J, pDiagonal->I, pDiagonal->J) * stretchWeight ) +
            ( bendingWork2(node->I, pDiagonal->I, pBendingPoint->J, node->J, pDiagonal->J, pBendingPoint->J) * bendWeight )
            + pDiagonal->cost;
    }

    // if the point is (x,1) the vertical stretching is infinite - don't calculate it
    if( node->coordinates.y == 1 )
    {
        float diagonalBack;
        float backDiagonal;

        PATH * bendingPoint;
        bendingPoint = findNode((int)node->coordinates.x - 2, (int)node->coordinates.y - 1);

        backDiagonal = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, bendingPoint->I, node->J, node->pParent->J, bendingPoint->J) * bendWeight )
            + node->pParent->cost;

        diagonalBack = ( stretchingWork(node->I, node->J, bendingPoint->pNextNode->I, bendingPoint->pNextNode->J) * stretchWeight ) +
            ( bendingWork2(node->I, bendingPoint->pNextNode->I, bendingPoint->I, node->J, bendingPoint->pNextNode->J, bendingPoint->J)
            * bendWeight )
            + bendingPoint->pNextNode->cost;
        if ( diagonalBack < backDiagonal )
        {
            node->north = true;
            node->west = true;
            return diagonalBack;
        }
        else
        {
            node->north = false;
            node->west = true;
            return backDiagonal;
        }
    }

    // if the point is (1,y) the horizontal stretching is infinite - don't calculate it
    if( node->coordinates.x == 1)
    {
        float upDiagonal;
        float diagonalUp;

        PATH * bendingPoint;
        PATH * upPoint;
        PATH * diagonalPoint;
        bendingPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 2);
        upPoint = findNode((int)node->coordinates.x, (int)node->coordinates.y - 1);
        diagonalPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 1);

        upDiagonal = ( stretchingWork(node->I, node->J, upPoint->I, upPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, upPoint->I, bendingPoint->I, node->J, upPoint->J, bendingPoint->J) * bendWeight )
            +upPoint->cost;

        diagonalUp = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->I, node->J, diagonalPoint->J, bendingPoint->J) * bendWeight )
            + diagonalPoint->cost;

        if( upDiagonal < diagonalUp )
        {
            node->north = true;
            node->west = false;
            return upDiagonal;
        }
        else
        {
            node->north = true;
            node->west = true;
            return diagonalUp;
        }
    }

    // if the point is (m_NoAcrossPoints, m_NoDownPoints)
    if( ( node->coordinates.x == m_NoAcrossPoints ) && ( node->coordinates.y == m_NoDownPoints ) )
    {
        PATH * bendingPoint;
        PATH * diagonalPoint;

        float upUp;
        float upDiagonal;
        float diagonalUp;
        float diagonalDiagonal;
        float diagonalAcross;
        float acrossDiagonal;
        float acrossAcross;

        bendingPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 2);
        diagonalPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 1);

        upUp = ( stretchingWork(node->I, node->J, diagonalPoint->pNextNode->I, diagonalPoint->pNextNode->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->pNextNode->I, bendingPoint->pNextNode->I, node->J, diagonalPoint->pNextNode->J,
            bendingPoint->pNextNode->J) * bendWeight )
            + diagonalPoint->pNextNode->cost;
        upDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->pNextNode->I, diagonalPoint->pNextNode->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->pNextNode->I, bendingPoint->I, node->J, diagonalPoint->pNextNode->J, bendingPoint->J) * bendWeight )
            + diagonalPoint->pNextNode->cost;
        diagonalUp = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->I, node->J, diagonalPoint->J, bendingPoint->J) * bendWeight )
            + diagonalPoint->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->pParent->I, node->J, diagonalPoint->J, bendingPoint->pParent->J)
            * bendWeight )
            + diagonalPoint->cost;
        diagonalAcross = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, diagonalPoint->pParent->I, node->J, diagonalPoint->J, diagonalPoint->pParent->J) * bendWeight )
            + diagonalPoint->cost;
        acrossDiagonal = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, diagonalPoint->pParent->I, node->J, node->pParent->J, diagonalPoint->pParent->J) * bendWeight )
            + node->pParent->cost;
        acrossAcross = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, node->pParent->pParent->I, node->J, node->pParent->J, node->pParent->pParent->J)
            * bendWeight )
            + node->pParent->cost;

        float min = upUp;
        node->north = true;
        node->west = false;
        if( upDiagonal < min )
        {
            node->north = true;
            node->west = false;
            min = upDiagonal;
        }
        if( diagonalUp < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalUp;
        }
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( diagonalAcross < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalAcross;
        }
        if( acrossDiagonal < min )
        {
            node->north = false;
            node->west = true;
            min = acrossDiagonal;
        }
        if( acrossAcross < min )
        {
            node->north = false;
            node->west = true;
            min = acrossAcross;
        }
        return min;
    }

    // if the point is /2, m_NoDownPoints, calculate back and diagonal
    if( ( node->coordinates.x == 2) && ( node->coordinates.y == m_NoDownPoints ) )
    {
        PATH * bendingPoint;
        PATH * diagonalPoint;

        float    diagonalUp;
        float    diagonalDiagonal;
        float    diagonalAcross;
        float    acrossDiagonal;

        bendingPoint = findNode(1, m_NoDownPoints - 2);
        diagonalPoint = findNode(1, m_NoDownPoints - 1);

        diagonalUp = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->I, node->J, diagonalPoint->J, bendingPoint->J) * bendWeight )
            + diagonalPoint->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->pParent->I, node->J, diagonalPoint->J, bendingPoint->pParent->J) * bendWeight )
            + diagonalPoint->cost;
        diagonalAcross = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, diagonalPoint->pParent->I, node->J, diagonalPoint->J, diagonalPoint->pParent->J) * bendWeight )
            + diagonalPoint->cost;
        acrossDiagonal = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, diagonalPoint->pParent->I, node->J, node->pParent->J, diagonalPoint->pParent->J) * bendWeight )
            + node->pParent->cost;

        float min = acrossDiagonal;
        node->north = false;
        node->west = true;
        if( diagonalAcross < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalAcross;
        }
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( diagonalUp < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalUp;
        }
        return min;
    }

    // if the point is (X>2, m_NoDownPoints) calculate back and diagonal
    if( ( node->coordinates.x > 2 ) && ( node->coordinates.y == m_NoDownPoints ) )
    {
        PATH * bendingPoint;
        PATH * diagonalPoint;

        float    diagonalUp;
        float    diagonalDiagonal;
        float    diagonalAcross;
        float    acrossDiagonal;
        float    straight;

        bendingPoint = findNode((int)node->coordinates.x - 1, (int)m_NoDownPoints - 2);
        diagonalPoint = findNode((int)node->coordinates.x - 1, (int)m_NoDownPoints - 1);

        diagonalUp = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->I, node->J, diagonalPoint->J, bendingPoint->J) * bendWeight )
            + diagonalPoint->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->pParent->I, node->J, diagonalPoint->J, bendingPoint->pParent->J)
            * bendWeight )
            + diagonalPoint->cost;
        diagonalAcross = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
            ( bendingWork2(node->I, diagonalPoint->I, diagonalPoint->pParent->I, node->J, diagonalPoint->J, diagonalPoint->pParent->J) * bendWeight )
            + diagonalPoint->cost;
        acrossDiagonal = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, diagonalPoint->pParent->I, node->J, node->pParent->J, diagonalPoint->pParent->J) * bendWeight )
            + node->pParent->cost;
        straight = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, node->pParent->pParent->I, node->J, node->pParent->J, node->pParent->pParent->J)
            * bendWeight )
            + node->pParent->cost;

        float min = acrossDiagonal;
        node->north = false;
        node->west = true;
        if( diagonalAcross < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalAcross;
        }
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( diagonalUp < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalUp;
        }
        if(straight < min )
        {
            node->north = false;
            node->west = true;
            min = straight;
        }
        return min;
    } // a page break drops this brace in the listing

    // if the point is (m_NoAcrossPoints, 2)...
    if( ( node->coordinates.x == m_NoAcrossPoints) && ( node->coordinates.y == 2 ) )
    {
        PATH * up;
        PATH * bendingPoint;

        float upDiagonal;
        float diagonalUp;
        float diagonalDiagonal;
        float diagonalAcross;

        up = findNode(m_NoAcrossPoints, 1);
        // CHANGED: the listing has `bendingPoint = (m_NoAcrossPoints - 1, 0 );`, a
        // comma expression (an int to a pointer) that does not compile; read as
        // findNode, as in the neighbouring branches. The branch is dead.
        bendingPoint = findNode(m_NoAcrossPoints - 1, 0 );

        upDiagonal = ( stretchingWork(node->I, node->J, up->I, up->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->I, bendingPoint->I, node->J, up->J, bendingPoint->J) * bendWeight )
            + up->cost;
        diagonalUp = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->I, node->J, up->pParent->J, bendingPoint->J) * bendWeight )
            + up->pParent->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->pParent->I, node->J, up->pParent->J, bendingPoint->pParent->J) *
            bendWeight )
            + up->pParent->cost;
        diagonalAcross = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, up->pParent->pParent->I, node->J, up->pParent->J, up->pParent->pParent->J) *
            bendWeight )
            + up->pParent->cost;

        float min;
        min = diagonalAcross;
        node->north = true;
        node->west = true;
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( diagonalUp < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalUp;
        }
        if( upDiagonal < min )
        {
            node->north = true;
            node->west = false;
            min = upDiagonal;
        }
        return min;
    }

    // if point is (m_NoAcrossPoints, y > 2)...
    if( node->coordinates.x == m_NoAcrossPoints )
    {
        PATH * up;
        PATH * bendingPoint;

        float upUp;
        float upDiagonal;
        float diagonalUp;
        float diagonalDiagonal;
        float diagonalAcross;

        up = findNode(m_NoAcrossPoints, 1);
        // CHANGED: the same comma expression as above; the branch is dead.
        bendingPoint = findNode(m_NoAcrossPoints - 1, 0 );

        upUp = ( stretchingWork(node->I, node->J, up->I, up->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->I, bendingPoint->pNextNode->I, node->J, up->J, bendingPoint->pNextNode->J) * bendWeight )
            + up->cost;
        upDiagonal = ( stretchingWork(node->I, node->J, up->I, up->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->I, bendingPoint->I, node->J, up->J, bendingPoint->J) * bendWeight )
            + up->cost;
        diagonalUp = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->I, node->J, up->pParent->J, bendingPoint->J) * bendWeight )
            + up->pParent->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->pParent->I, node->J, up->pParent->J, bendingPoint->pParent->J) *
            bendWeight )
            + up->pParent->cost;
        diagonalAcross = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, up->pParent->pParent->I, node->J, up->pParent->J, up->pParent->pParent->J) *
            bendWeight )
            + up->pParent->cost;

        float min;
        min = upUp;
        node->north = true;
        node->west = false;
        if( diagonalAcross < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalAcross;
        }
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( diagonalUp < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalUp;
        }
        if( upDiagonal < min )
        {
            node->north = true;
            node->west = false;
            min = upDiagonal;
        }
        return min;
    }

    // if the point is on the second row (x, 2) there is no vertical stretching
    if( node->coordinates.y == 2 )
    {
        PATH * up;
        PATH * bendingPoint;

        float upDiagonal;
        float diagonalUp;
        float diagonalDiagonal;
        float diagonalAcross;
        float acrossAcross;

        up = findNode((int)node->coordinates.x, 1);
        bendingPoint = findNode((int)node->coordinates.x - 1, 0 );

        upDiagonal = ( stretchingWork(node->I, node->J, up->I, up->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->I, bendingPoint->I, node->J, up->J, bendingPoint->J) * bendWeight )
            + up->cost;
        diagonalUp = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->I, node->J, up->pParent->J, bendingPoint->J) * bendWeight )
            + up->pParent->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->pParent->I, node->J, up->pParent->J, bendingPoint->pParent->J) *
            bendWeight )
            + up->pParent->cost;
        diagonalAcross = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, up->pParent->pParent->I, node->J, up->pParent->J, up->pParent->pParent->J) *
            bendWeight )
            + up->pParent->cost;
        acrossAcross = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, node->pParent->pParent->I, node->J, node->pParent->J, node->pParent->pParent->J)
            * bendWeight )
            + node->pParent->cost;

        float min;
        min = diagonalAcross;
        node->north = true;
        node->west = true;
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( diagonalUp < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalUp;
        }
        if( upDiagonal < min )
        {
            node->north = true;
            node->west = false;
            min = upDiagonal;
        }
        if( acrossAcross < min )
        {
            node->north = false;
            node->west = false;
            min = acrossAcross;
        }
        return min;
    }

    // if the point is on the second column (2,y) there is no horizontal stretching.
    if( node->coordinates.x == 2 )
    {
        PATH * up;
        PATH * bendingPoint;

        float upUp;
        float upDiagonal;
        float diagonalUp;
        float diagonalDiagonal;
        float diagonalAcross;
        float acrossDiagonal;

        up = findNode((int)node->coordinates.x, (int)node->coordinates.y - 1 );
        bendingPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 2 );

        upUp = ( stretchingWork(node->I, node->J, up->I, up->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->I, bendingPoint->pNextNode->I, node->J, up->J, bendingPoint->pNextNode->J) * bendWeight )
            + up->cost;
        upDiagonal = ( stretchingWork(node->I, node->J, up->I, up->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->I, bendingPoint->I, node->J, up->J, bendingPoint->J) * bendWeight )
            + up->cost;
        diagonalUp = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->I, node->J, up->pParent->J, bendingPoint->J) * bendWeight )
            + up->pParent->cost;
        diagonalDiagonal = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, bendingPoint->pParent->I, node->J, up->pParent->J, bendingPoint->pParent->J) *
            bendWeight )
            + up->pParent->cost;
        diagonalAcross = ( stretchingWork(node->I, node->J, up->pParent->I, up->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, up->pParent->I, up->pParent->pParent->I, node->J, up->pParent->J, up->pParent->pParent->J) *
            bendWeight )
            + up->pParent->cost;
        acrossDiagonal = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
            ( bendingWork2(node->I, node->pParent->I, up->pParent->pParent->I, node->J, node->pParent->J, up->pParent->pParent->J) *
            bendWeight )
            + node->pParent->cost;

        float min;
        min = upUp;
        node->north = true;
        node->west = false;
        if( diagonalAcross < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalAcross;
        }
        if( diagonalDiagonal < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalDiagonal;
        }
        if( diagonalUp < min )
        {
            node->north = true;
            node->west = true;
            min = diagonalUp;
        }
        if( upDiagonal < min )
        {
            node->north = true;
            node->west = false;
            min = upDiagonal;
        }
        if( acrossDiagonal < min )
        {
            node->north = false;
            node->west = true;
            min = acrossDiagonal;
        }
        return min;
    } // a page break drops this brace in the listing

    PATH * bendingPoint;
    PATH * diagonalPoint;

    float upUp;
    float upDiagonal;
    float diagonalUp;
    float diagonalDiagonal;
    float diagonalAcross;
    float acrossDiagonal;
    float acrossAcross;

    bendingPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 2);
    diagonalPoint = findNode((int)node->coordinates.x - 1, (int)node->coordinates.y - 1);

    upUp = ( stretchingWork(node->I, node->J, diagonalPoint->pNextNode->I, diagonalPoint->pNextNode->J) * stretchWeight ) +
        ( bendingWork2(node->I, diagonalPoint->pNextNode->I, bendingPoint->pNextNode->I, node->J, diagonalPoint->pNextNode->J,
        bendingPoint->pNextNode->J) * bendWeight )
        + diagonalPoint->pNextNode->cost;
    upDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->pNextNode->I, diagonalPoint->pNextNode->J) * stretchWeight ) +
        ( bendingWork2(node->I, diagonalPoint->pNextNode->I, bendingPoint->I, node->J, diagonalPoint->pNextNode->J, bendingPoint->J) * bendWeight )
        + diagonalPoint->pNextNode->cost;
    diagonalUp = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
        ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->I, node->J, diagonalPoint->J, bendingPoint->J) * bendWeight )
        + diagonalPoint->cost;
    diagonalDiagonal = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
        ( bendingWork2(node->I, diagonalPoint->I, bendingPoint->pParent->I, node->J, diagonalPoint->J, bendingPoint->pParent->J)
        * bendWeight )
        + diagonalPoint->cost;
    diagonalAcross = ( stretchingWork(node->I, node->J, diagonalPoint->I, diagonalPoint->J) * stretchWeight ) +
        ( bendingWork2(node->I, diagonalPoint->I, diagonalPoint->pParent->I, node->J, diagonalPoint->J, diagonalPoint->pParent->J) * bendWeight )
        + diagonalPoint->cost;
    acrossDiagonal = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
        ( bendingWork2(node->I, node->pParent->I, diagonalPoint->pParent->I, node->J, node->pParent->J, diagonalPoint->pParent->J) * bendWeight )
        + node->pParent->cost;
    acrossAcross = ( stretchingWork(node->I, node->J, node->pParent->I, node->pParent->J) * stretchWeight ) +
        ( bendingWork2(node->I, node->pParent->I, node->pParent->pParent->I, node->J, node->pParent->J, node->pParent->pParent->J) * bendWeight )
        + node->pParent->cost;

    float min = upUp;
    node->north = true;
    node->west = false;
    if( upDiagonal < min )
    {
        node->north = true;
        node->west = false;
        min = upDiagonal;
    }
    if( diagonalUp < min )
    {
        node->north = true;
        node->west = true;
        min = diagonalUp;
    }
    if( diagonalDiagonal < min )
    {
        node->north = true;
        node->west = true;
        min = diagonalDiagonal;
    }
    if( diagonalAcross < min )
    {
        node->north = true;
        node->west = true;
        min = diagonalAcross;
    }
    if( acrossDiagonal < min )
    {
        node->north = false;
        node->west = true;
        min = acrossDiagonal;
    }
    if( acrossAcross < min )
    {
        node->north = false;
        node->west = true;
        min = acrossAcross;
    }
    return min;
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::stretchingWork
//     Takes in 4 points and returns the work required to stretch one line to the other
//
////////////////////////////////////////////////////////////////////////////////

float CSederberg::stretchingWork(MYPOINT a, MYPOINT b, MYPOINT c, MYPOINT d)
{
    const float Cs = 0.5f;
    // This is a constant and is used so the bending work doesn't have
    // too great a say in the algorithm.
    const float Ks = .1f;

    // the exponential to infer a degree of elasticity into the stretch
    const float Es = 1;
    (void)Cs; (void)Ks; (void)Es; // as in the original: unused

    float work; // the value to be returned.
    float L0;
    float L1;

    // need to multiply up the y values by about 10,000 otherwise they don't
    // have an impact on the length of a segment and the work value comes out
    // at almost 0, as both lines will be pretty much the same length.
    float average = ( a.y + b.y + c.y + d.y ) / 4;
    int count = 0;
    int scale = 1;
    int intAverage = toInt(average); // CHANGED: (int) -> toInt

    if( average != 0 )
    {
        while ( intAverage == 0 )
        {
            average = average * 10;
            intAverage = toInt(average); // CHANGED: (int) -> toInt
            count++;
        }
    }
    if ( count != 0 )
    {
        scale = toInt(pow(10, count)); // CHANGED: int = double -> toInt
    }

    a.y = a.y * scale;
    b.y = b.y * scale;
    c.y = c.y * scale;
    d.y = d.y * scale;

    L0 = sqrt( pow( a.x - c.x, 2 ) + pow( a.y - c.y, 2 ) );
    L1 = sqrt( pow( b.x - d.x, 2 ) + pow( b.y - d.y, 2 ) );
    // work function

    work = fabs(L0 - L1)/5;

    if( work < 0 )
    {
        work = work * - 1;
    }
    return work;
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::plotPath
//     Keeps making new nodes and calculating their cost.
//
////////////////////////////////////////////////////////////////////////////////

void CSederberg::plotPath()
{
    m_pNewPathNode = new PATH[m_NoDownPoints * m_NoAcrossPoints](); // CHANGED: value-initialised
    for(int j = 0; j < m_NoDownPoints; j++)
    {
        for(int i = 0; i < m_NoAcrossPoints; i++)
        {
            m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].I.x = m_pAcross[i].x;
            m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].I.y = m_pAcross[i].y;
            m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].J.x = m_pDown[j].x;
            m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].J.y = m_pDown[j].y;

            m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].coordinates.x = (float)i;
            m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].coordinates.y = (float)j;

            // now insert the new node before the tail
            if( ( ( j * m_NoAcrossPoints ) + i ) == 0 )
            {
                m_pGridPath->pNextNode = m_pNewPathNode;
                m_pNewPathNode[0].pParent = m_pGridPath;
                m_pNewPathNode[0].pNextNode = m_pGridEnd;
                m_pGridEnd->pParent = &m_pNewPathNode[0];
            }
            else
            {
                if( ( ( j * m_NoAcrossPoints ) + i ) == ( m_NoDownPoints * m_NoAcrossPoints ) )
                {
                    m_pGridEnd->pParent = &m_pNewPathNode[m_NoDownPoints * m_NoAcrossPoints];
                    m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].pParent = &m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i - 1 ];
                    m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i - 1 ].pNextNode = &m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ];
                    m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].pNextNode = m_pGridEnd;
                }
                else
                {
                    m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].pParent = &m_pNewPathNode[ ( j * m_NoAcrossPoints - 1 ) + i ];
                    m_pNewPathNode[ ( j * m_NoAcrossPoints - 1 ) + i ].pNextNode = &m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ];
                    m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ].pNextNode = m_pGridEnd;
                    m_pGridEnd->pParent = &m_pNewPathNode[ ( j * m_NoAcrossPoints ) + i ];
                }
            }
            m_pGridEnd->pParent->cost = ( calculateWork(m_pGridEnd->pParent) );
        }
    }

    PATH * currentNode = m_pGridPath->pNextNode;
    // if the pNextNode is 0, we have reached the tail node.
    while( currentNode->pNextNode != 0 )
    {
        currentNode->cost = currentNode->cost;
        gridInfo<<currentNode->cost<<" ";
        if( currentNode->coordinates.y != currentNode->pNextNode->coordinates.y )
        {
            gridInfo<<"\n";
        }
        currentNode = currentNode->pNextNode;
    }
    gridInfo<<"\n";

    // reuse current node.
    float cost = 0.0f;
    PATH * costingNode;

    currentNode = m_pGridEnd->pParent;
    do
    {
        // no need to check work values - must go in a certain direction
        if( ( currentNode->coordinates.x == 0 ) && ( currentNode->coordinates.y == 0 ) )
        {
            // at the (0,0) position - do nothing;
        }
        if( currentNode->coordinates.x == 0 )
        {
            // at the side of the grid - force up
            currentNode->north = true;
            currentNode->west = false;
            m_vOptimalPath.push_back(currentNode->coordinates);
        }
        if( currentNode->coordinates.y == 0 )
        {
            // at the top of the grid - force across
            currentNode->north = false;
            currentNode->west = true;
            m_vOptimalPath.push_back(currentNode->coordinates);
        }
        if( ( currentNode->coordinates.x == 1 ) && ( currentNode->coordinates.y == 1 ) )
        {
            // at position (1,1) - force diagonal
            currentNode->north = true;
            currentNode->west = true;
            m_vOptimalPath.push_back(currentNode->coordinates);
        }
        // must check work values - direction is unset.
        if( ( currentNode->coordinates.x == 1 ) && ( currentNode->coordinates.y == 0 ) )
        {
            // need to check diagonal and up
            // diagonal
            costingNode = findNode(currentNode->coordinates.x - 1, currentNode->coordinates.y - 1);
            cost = costingNode->cost;
            currentNode->north = true;
            currentNode->west = true;
            costingNode = findNode(currentNode->coordinates.x, currentNode->coordinates.y - 1);
            if( costingNode->cost < cost )
            {
                currentNode->west = false;
            }
            m_vOptimalPath.push_back(currentNode->coordinates);
        }
        if( ( currentNode->coordinates.x == 0 ) && ( currentNode->coordinates.y == 1 ) )
        {
            // need to check diagonal and side
            // diagonal
            costingNode = findNode(currentNode->coordinates.x - 1, currentNode->coordinates.y - 1);
            cost = costingNode->cost;
            currentNode->north = true;
            currentNode->west = true;
            costingNode = findNode(currentNode->coordinates.x - 1, currentNode->coordinates.y);
            if( costingNode->cost < cost )
            {
                //cost = costingNode->cost;
                currentNode->north = false;
            }
            m_vOptimalPath.push_back(currentNode->coordinates);
        }
        MYPOINT previousPoint;
        bool across = true;
        bool up = true;
        // we need to check if the choice of the next node is restricted by an up or across movement.
        // however, if we are just starting, this won't be an issue. The start is detected by looking
        // at the next node variable of the current node - this will point to the end node on startup.
        if(currentNode->pNextNode == m_pGridEnd)
        {
            // need to check diagonal, side and up
            // diagonal
            costingNode = findNode(currentNode->coordinates.x - 1, currentNode->coordinates.y - 1);
            cost = costingNode->cost;
            currentNode->north = true;
            currentNode->west = true;
            //up
            costingNode = findNode(currentNode->coordinates.x, currentNode->coordinates.y - 1);
            if( costingNode->cost < cost )
            {
                cost = costingNode->cost;
                currentNode->west = false;
            }
            // side
            costingNode = findNode(currentNode->coordinates.x - 1, currentNode->coordinates.y);
            if( costingNode->cost < cost )
            {
                currentNode->north = false;
                currentNode->west = true;
            }
            m_vOptimalPath.push_back(currentNode->coordinates);
        }
        else
        {
            if( ( currentNode->coordinates.x > 1 ) && ( currentNode->coordinates.y > 1 ) )
            {
                // before doing anything - check what the previous point was - from this decide if either
                // up or across moves are illegal.
                previousPoint = m_vOptimalPath[m_vOptimalPath.size() - 1];
                // Diagonal
                if( ( ( previousPoint.x - 1 ) == currentNode->coordinates.x ) && ( ( previousPoint.y - 1 ) == currentNode->coordinates.y ) )
                {
                    across = true;
                    up = true;
                }
                if( ( ( previousPoint.x ) == currentNode->coordinates.x ) && ( ( previousPoint.y - 1 ) == currentNode->coordinates.y ) )
                {
                    across = false;
                    up = true;
                }
                if( ( ( previousPoint.x - 1 ) == currentNode->coordinates.x ) && ( ( previousPoint.y ) == currentNode->coordinates.y ) )
                {
                    across = true;
                    up = false;
                }

                // need to check diagonal, side and up
                // diagonal
                costingNode = findNode(currentNode->coordinates.x - 1, currentNode->coordinates.y - 1);
                cost = costingNode->cost;
                currentNode->north = true;
                currentNode->west = true;
                //up
                if( up == true )
                {
                    costingNode = findNode(currentNode->coordinates.x, currentNode->coordinates.y - 1);
                    if( costingNode->cost < cost )
                    {
                        cost = costingNode->cost;
                        currentNode->west = false;
                    }
                }
                // side
                if( across == true )
                {
                    costingNode = findNode(currentNode->coordinates.x - 1, currentNode->coordinates.y);
                    if( costingNode->cost < cost )
                    {
                        currentNode->north = false;
                        currentNode->west = true;
                    }
                }
                m_vOptimalPath.push_back(currentNode->coordinates);
            }
            // if the point has x < 1 or y < 1 it needs to be forced along to the origin.
            else
            {
                if( ( currentNode->coordinates.x == 1 ) && ( currentNode->coordinates.y > 1 ) )
                {
                    currentNode->north = true;
                    currentNode->west = false;
                    m_vOptimalPath.push_back(currentNode->coordinates);
                }
                // RECONSTRUCTED from here to the end of plotPath (the page is missing):
                // the mirror case, row 1 forced across; then the step to the chosen
                // neighbour, until (0, 0), which is recorded once.
                if( ( currentNode->coordinates.y == 1 ) && ( currentNode->coordinates.x > 1 ) )
                {
                    currentNode->north = false;
                    currentNode->west = true;
                    m_vOptimalPath.push_back(currentNode->coordinates);
                }
            }
        }
        currentNode = findNode((int)currentNode->coordinates.x - ( currentNode->west ? 1 : 0 ),
                               (int)currentNode->coordinates.y - ( currentNode->north ? 1 : 0 ));
    }
    while( !( ( currentNode->coordinates.x == 0 ) && ( currentNode->coordinates.y == 0 ) ) );
    m_vOptimalPath.push_back(currentNode->coordinates);
}

// RECONSTRUCTED: the signature (the page with it is missing), from the declaration.
void CSederberg::insertPathNode(PATH * pPreviousNode, PATH * pNewNode)
{
    PATH * pNextTemp;
    PATH * pParentTemp;

    pNextTemp = pPreviousNode->pNextNode;
    pParentTemp = pPreviousNode;
    pPreviousNode->pNextNode = pNewNode;
    pNewNode->pNextNode = pNextTemp;
    pNewNode->pParent = pParentTemp;
    pNextTemp->pParent = pNewNode;
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::findNode
// Returns a pointer to the node at (x,y)
////////////////////////////////////////////////////////////////////////////////

PATH * CSederberg::findNode(int x, int y)
{
    // CHANGED: checked (the original indexes past the grid for x or y out of range).
    if( x < 0 || y < 0 || x >= m_NoAcrossPoints || y >= m_NoDownPoints )
    {
        out_of_bounds(x < 0 || x >= m_NoAcrossPoints ? "CSederberg::findNode x" : "CSederberg::findNode y",
                      x < 0 || x >= m_NoAcrossPoints ? x : y, x < 0 || x >= m_NoAcrossPoints ? m_NoAcrossPoints : m_NoDownPoints);
    }
    return &m_pNewPathNode[ ( m_NoAcrossPoints * y ) + x ];
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::findOptimalPath
// Fills a vector array with the optimal path from (0,0) to (m_NoAcrossPoints, m_NoDownPoints)
//
////////////////////////////////////////////////////////////////////////////////

void CSederberg::findOptimalPath()
{
    if(m_vOptimalPath.empty() != true )
    {
        m_vOptimalPath.clear();
    }
    if(m_vPathResult.empty() != true )
    {
        m_vPathResult.clear();
    }
    DIRECTION immediate = diagonal;
    DIRECTION further = diagonal;
    (void)immediate; (void)further; // as in the original: unused

    // this puts all the points in and gets the best path through them.
    plotPath();

    // empty the function vector
    m_vFunctionVector.clear();
    int size = (int)m_vOptimalPath.size();

    MYPOINT result;

    int outputPosition = 0;
    int pathPosition = 1;

    // left moves records how many times we move left on the grid, so we know which across point
    // to map to a down point in the case of a substitution.
    int leftMoves = 0;
    // similarly for moving down
    int downMoves = 0;
    (void)outputPosition; (void)leftMoves; (void)downMoves; // as in the original: unused

    bool exit = false;

    do
    {
        // clear the function vector
        m_vFunctionVector.clear();
        // diagonal
        MYPOINT diagPoint1;
        MYPOINT diagPoint2;
        diagPoint1 = m_vOptimalPath[size - 1 - pathPosition];
        diagPoint2 = m_vOptimalPath[size - pathPosition];
        if( ( diagPoint1.x == diagPoint2.x + 1 )
            && ( diagPoint1.y == diagPoint2.y + 1 ) )
        {

            // This is where merging the pose and the animation signals occurs
            // Currently, it is set to shift the animation about the pose
            // A 50/50 blend should be coded here.
            // shifting
            // get the average value of the down signal
            float average = 0.0f;
            for( int i = 0; i < m_NoDownPoints; i++ )
            {
                average = average + m_pDown[i].y;
            }
            average = average/m_NoDownPoints;
            float shift = m_pAcross[0].y - average;

            // next point is on a diagonal - straight swap
            MYPOINT pointToPush;
            pointToPush.x = m_pAcross[(int)m_vOptimalPath[size - pathPosition].x].x;
            //Put in the shift line when mixing a pose with an animation
            // CHANGED: checked: the down array is indexed with an across coordinate.
            pointToPush.y = at(m_pDown, (int)m_vOptimalPath[size - pathPosition].x, m_NoDownPoints, "findOptimalPath m_pDown").y + shift;
            m_vPathResult.push_back(pointToPush);
            pathPosition++;
        }

        // across
        else
        {
            MYPOINT acrossPoint1;
            MYPOINT acrossPoint2;
            MYPOINT pushingPoint;
            acrossPoint1 = m_vOptimalPath[size - 1 - pathPosition];
            acrossPoint2 = m_vOptimalPath[size - pathPosition];
            if( ( acrossPoint1.x == acrossPoint2.x + 1 )
                && ( acrossPoint1.y == acrossPoint2.y ) )
            {
                // push the point to the averaging vector
                pushingPoint = m_pAcross[(int)acrossPoint2.x/*leftMoves*/];
                m_vFunctionVector.push_back(pushingPoint);

                // while the next point is across as well, push it to the fuction vector
                do
                {
                    // push point to function vector
                    pushingPoint = m_pAcross[(int)m_vOptimalPath[size - 1 - pathPosition].x];
                    m_vFunctionVector.push_back(pushingPoint);
                    pathPosition++;
                    if( ( size - pathPosition ) == 0 )
                    {
                        exit = true;
                    }
                    else
                    {
                        if ( ( m_vOptimalPath[size - 1 - pathPosition].x == m_vOptimalPath[size - pathPosition].x + 1 )
                            && ( m_vOptimalPath[size - 1 - pathPosition].y == m_vOptimalPath[size - pathPosition].y ) )
                        {
                            exit = false;
                        }
                        else
                        {
                            exit = true;
                        }
                    }
                }
                while( exit == false );
                exit = false;
                result = average(m_vFunctionVector);
                m_vPathResult.push_back(result);
                m_vFunctionVector.clear();
                pathPosition++;
            }
            // down
            else
            {
                bool twoOr4 = false;
                m_vFunctionVector.clear();
                MYPOINT downPoint1 = m_vOptimalPath[size - 1 - pathPosition];
                MYPOINT downPoint2 = m_vOptimalPath[size - pathPosition];
                if( ( downPoint1.x == downPoint2.x )
                    && ( downPoint1.y == downPoint2.y + 1 ) )
                {
                    // CHANGED: checked (index -1 for a run down the first column).
                    m_vFunctionVector.push_back(at(m_pAcross, (int)downPoint2.x - 1, m_NoAcrossPoints, "findOptimalPath m_pAcross"));

                    if ( (int)downPoint2.x < m_NoAcrossPoints )
                    {
                        m_vFunctionVector.push_back(m_pAcross[(int)downPoint2.x]);
                    }
                    else
                    {
                        m_vFunctionVector.push_back(m_pAcross[(int)downPoint2.x - 1]);
                    }
                    // check that the value is in range

                    twoOr4 = true;
                    if( (int)downPoint2.x + 1 < m_NoAcrossPoints )
                    {
                        m_vFunctionVector.push_back(m_pAcross[(int)downPoint2.x + 1 ]);
                    }
                    else
                    {
                        m_vFunctionVector.push_back(m_pAcross[(int)downPoint2.x - 1]);
                    }

                    // need to scale up the y values so they aren't considers a straight line
                    // first, get the average of the points
                    int count = 0;
                    int scale = 1;
                    float average = 0.0f;
                    bool scaledEnough = false;
                    bool abort = false;
                    int r;
                    for(r = 0; r < (int)m_vFunctionVector.size(); ++r)
                    {
                        float number = m_vFunctionVector[r].y;
                        if( ( number < 0.0000001 ) && ( number > -0.0000001 ) )
                        {
                            abort = true;
                        }
                    }
                    if(abort == false)
                    {
                        do
                        {
                            for ( int q = 0; q < (int)m_vFunctionVector.size(); q++ )
                            {
                                average = m_vFunctionVector[q].y * pow(10, count);
                                if ( average > 1.000000f )
                                {
                                    scaledEnough = true;
                                }
                            }
                            if( scaledEnough == false )
                            {
                                count++;
                            }
                        }
                        // CHANGED: the original loops forever (undefined behaviour in C++)
                        // when no control point is positive; it stops at 10^9, the largest
                        // power of ten an int holds (a positive point >= 1e-7 stops it by 10^8).
                        while( scaledEnough == false && count < 9 );
                    }
                    // need to reduce the value of count by 1, as it has been increased once after the
                    // counting was meant to finish.
                    if(abort == true)
                    {
                        scale = 0;
                    }
                    else
                    {
                        scale = count;
                    }
                    scale = toInt(pow(10.0f, scale)); // CHANGED: int = double -> toInt
                    for( int s = 0; s < (int)m_vFunctionVector.size(); s++ )
                    {
                        m_vFunctionVector[s].y = m_vFunctionVector[s].y * scale;
                    }

                    // this should return a bspline
                    // figure out how many down moves are carried out
                    // insert each down move into the bspline and get a value out
                    // this value goes into the result
                    bSpline cSpline;
                    // this gets the bSpline object
                    // list out the values of the m_vFunction vector - for debugging only
                    MYPOINT firstSplinePoint = m_vFunctionVector[0];
                    MYPOINT secondSplinePoint = m_vFunctionVector[1];
                    MYPOINT thirdSplinePoint = m_vFunctionVector[2];
                    (void)firstSplinePoint; (void)secondSplinePoint; (void)thirdSplinePoint;
                    cSpline = getBSpline(m_vFunctionVector);
                    int noUps = 1;
                    float increment = 0.0f;
                    MYPOINT splinePoint;
                    do
                    {
                        pathPosition++;
                        noUps++;
                        if( ( size - pathPosition ) == 0 )
                        {
                            exit = true;
                        }
                        else
                        {
                            if( ( m_vOptimalPath[size - 1 - pathPosition].x == m_vOptimalPath[size - pathPosition].x )
                                && ( m_vOptimalPath[size - 1 - pathPosition].y == m_vOptimalPath[size - pathPosition].y + 1 ) )
                            {
                                exit = false;
                            }
                            else
                            {
                                exit = true;
                            }
                        }
                    } while( exit == false );
                    exit = false;
                    // noUps has the number of up moves.
                    // this should be divided into 3
                    increment = 3/(float)noUps;

                    // previous x/time value - this is needed as the spline function returns values between
                    // 0 and 3. This will mess up the time of the samples, so they need to be offset by
                    // the time of the sample before the b spline occurs.
                    // This time should be set to the value that was last pushed to the result vector.

                    int previousTimeSize = m_vPathResult.size();
                    // CHANGED: checked (index -1 when the path starts with a run down).
                    float previousTime = at(m_vPathResult, previousTimeSize - 1, "findOptimalPath m_vPathResult").x;
                    float functionVectorSize = m_vFunctionVector.size();
                    (void)previousTime;

                    // take values from the spline here
                    float UValue = 2.0f;
                    // the number of points is one less than the number of up moves because
                    // the first point in the up moves is a diagonal move from the previous point
                    // and as such, is treated as a diagonal move.
                    int numberOfOutputPoints = noUps ;
                    if ( twoOr4 == true )
                    {
                        // subtract 2 from the number of elements in the function vector

                        // CHANGED: the listing's `increment = 1.0f / functionVectorSize * / (
                        // numberOfOutputPoints + 1 );` does not compile (a scan-damaged comment?);
                        // read as the spline's one unit of u spread over the run.
                        increment = 1.0f / ( numberOfOutputPoints + 1 );
                    }
                    else
                    {
                        // subtract 4 from the number of elements in the function vector
                        increment = functionVectorSize / ( numberOfOutputPoints + 1 );
                    }
                    twoOr4 = false;
                    int pointsOutput = 0;
                    while ( pointsOutput != numberOfOutputPoints )
                    {
                        splinePoint = cSpline.getUResult(UValue);
                        // undo the scale
                        splinePoint.y = splinePoint.y / scale;
                        // debug variables
                        float endTime = m_vFunctionVector[m_vFunctionVector.size() - 1].x;
                        float startTime = m_vFunctionVector[2].x;
                        (void)endTime; (void)startTime;
                        // end debug variables

                        m_vPathResult.push_back(splinePoint);
                        pointsOutput++;
                        UValue = UValue + increment;
                    }
                    pathPosition++;
                }
                // CHANGED: a duplicate node (neither diagonal, across nor down) would
                // loop forever here; reported instead. The reconstructed plotPath
                // never records one.
                else
                {
                    out_of_bounds("findOptimalPath: a path step that is no move, at", pathPosition, size);
                }
            }
        }
    }
    while ( pathPosition < size - 1 );

    // push a straight average of the last 2 points.
    MYPOINT lastResultPoint;
    // The time of the last point will be the same as the time of one of the last samples
    // The rotation of the last point will be an average of the 2 last samples.
    lastResultPoint.x = m_pAcross[m_NoAcrossPoints - 1].x;
    lastResultPoint.y = ( m_pAcross[m_NoAcrossPoints - 1].y + m_pDown[m_NoDownPoints - 1].y ) / 2;
    // The range of values in m_vPathResult needs to be 0-31, but its 0-30, so taking an average between point 29,
    // and the value destined for 30, and putting that in 30 and the point for 30 in 31.
    int pathsize = m_vPathResult.size();
    float x = at(m_vPathResult, pathsize - 1, "findOptimalPath m_vPathResult").x; // CHANGED: checked
    float y = m_vPathResult[pathsize-1].y;
    MYPOINT average;
    // x holds the time of the second last sample.
    average.x = x;
    average.y = ( y + lastResultPoint.y ) / 2;
    m_vPathResult.push_back(average);
    m_vPathResult.push_back(lastResultPoint);
    int PathResultSize = m_vPathResult.size();
    (void)PathResultSize;
    m_vLastPath = m_vOptimalPath; // ADDED for the bridge
    m_vOptimalPath.clear();
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::average
// Takes in a vector of numbers, and returns the average of the numbers
//
////////////////////////////////////////////////////////////////////////////////

MYPOINT CSederberg::average(std::vector<MYPOINT> &value)
{
    int i = (int)value.size();
    float sumX = 0.0f;
    float sumY = 0.0f;
    for(int j = 0; j < i; j++)
    {
        sumX = sumX + value[j].x;
        sumY = sumY + value[j].y;
    }
    MYPOINT mean;
    mean.x = sumX/i;
    mean.y = sumY/i;
    return mean;
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::bSplineEvaluator
// Takes in a vector of numbers and forms a bSpline from them.
// Returns the center of the Spline.
//
////////////////////////////////////////////////////////////////////////////////

MYPOINT CSederberg::bSplineEvaluator(std::vector<MYPOINT> &value)
{
    bSpline cSpline;

    // get the size of the vector
    int i = (int)value.size();
    // iterate through the value vector passing each point into a bspline object.
    for( int j = 0; j < i; j++ )
    {
        cSpline.enterControlPoint(value[j]);
    }
    return cSpline.getUResult((float)(i+1)/2);
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::getBSpline
//     Takes in a vector of numbers and returns a bSpline from them.
//
////////////////////////////////////////////////////////////////////////////////

bSpline CSederberg::getBSpline(std::vector<MYPOINT> &value)
{
    bSpline cSpline;

    // get the size of the vector
    int i = (int)value.size();
    // iterate through the value vector passing each point into a bspline object.
    for( int j = 0; j < i; j++ )
    {
        cSpline.enterControlPoint(value[j]);
    }
    return cSpline;
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::bendingWork2
//     Takes in 6 points, to form 2, 2 semgent lines. Gets the difference in angles
//     between the 2 lines.
//
////////////////////////////////////////////////////////////////////////////////

float CSederberg::bendingWork2(MYPOINT a, MYPOINT b, MYPOINT c, MYPOINT d, MYPOINT e, MYPOINT f)
{
    // check if one point is a local minimum, and if the other is a local maximum
    // if this is the case, one of the angles needs to be inverted before getting
    // the cos as per the paper

    bool invert = false;
    bool firstmax = false;
    bool firstmin = false;
    bool secondmax = false;
    bool secondmin = false;
    if( ( b.y > a.y ) && ( b.y > c.y ) )
    {
        firstmax = true;
    }
    else
    {
        if ( ( b.y < a.y ) && ( b.y < c.y ) )
        {
            firstmin = true;
        }
    }

    if( ( e.y > d.y ) && ( e.y > f.y ) )
    {
        secondmax = true;
    }
    else
    {
        if ( ( e.y < d.y ) && ( e.y < f.y ) )
        {
            secondmin = true;
        }
    }

    if ( ( firstmax == true ) && ( secondmin == true ) )
    {
        invert = true;
    }
    else
    {
        if ( ( firstmin == true ) && ( secondmax == true ) )
        {
            invert = true;
        }
        else
        {
            invert = false;
        }
    }

    float average = ( a.y + b.y + c.y + d.y + e.y + f.y ) / 6;
    int count = 0;
    int scale = 1;
    int intAverage = toInt(average); // CHANGED: (int) -> toInt

    if( average != 0 )
    {
        while ( intAverage == 0 )
        {
            average = average * 10;
            intAverage = toInt(average); // CHANGED: (int) -> toInt
            count++;
        }
    }
    if ( count != 0 )
    {
        scale = toInt(pow(10, count)); // CHANGED: int = double -> toInt
    }

    // scale up the y values by 100000 as they are too small
    // when compared to the time between samples
    //int scale = 10000;
    a.y = a.y * scale;
    b.y = b.y * scale;
    c.y = c.y * scale;
    d.y = d.y * scale;
    e.y = e.y * scale;
    f.y = f.y * scale;
    // take the first 3 points, centre them at [0,0]
    a.x = a.x - b.x;
    a.y = ( a.y - b.y );

    c.x = c.x - b.x;
    c.y = ( c.y - b.y );

    b.x = 0.0f;
    b.y = 0.0f;

    float hypOne = sqrt( ( a.x * a.x ) + ( a.y * a.y ) );
    float cosOne;
    float sinOne;
    float firstAngle;
    MYPOINT anglePoint;
    // if the hyp is 0, a is at the origin. Assume its on the positive x axis giving
    // cos = 1 and sin = 0.
    if( FloatAlmostEquals(hypOne, 0.0f) )
    {
        cosOne = 1.0f;
        sinOne = 0.0f;
        firstAngle = 3.1415920f;
    }
    else
    {
        cosOne = a.x/hypOne;
        sinOne = a.y/hypOne;

        // anglePoint holds c after it has been rotated to refelect a being lined up with the x axis.

        anglePoint.x = ( cosOne * c.x ) + ( sinOne * c.y );
        anglePoint.y = ( -sinOne * c.x ) + ( cosOne * c.y );

        // FloatAlmostEquals(0.f, 0.f);
        // If the point lies on the y axis (x == 0) then the angle is 90 degrees.
        // this would be a divid by 0 - giving infinity, the atan of which is 90.
        if(FloatAlmostEquals(anglePoint.x, 0.0f))
        {
            if(FloatAlmostEquals(anglePoint.y, 0.0f))
            {
                firstAngle = 3.1415920f; // 180 degrees
            }
            else
            {
                if(anglePoint.y > 0 )
                {
                    firstAngle = 1.7123889f; // 90 degrees in radians.
                }
                else
                {
                    firstAngle = 4.712388f; // y is negative, 270 degrees.
                }
            }
        }
        // point is not on the x axis, there will be no divide by 0.
        // need to suss out what quadrant the point is in.
        // first quadrant
        else
        {
            if( ( anglePoint.x > 0 ) && ( anglePoint.y >= 0 ) )
            {
                firstAngle = atan( anglePoint.y / anglePoint.x );
            }
            else
            {
                // second quadrant
                if( ( anglePoint.x < 0 ) && ( anglePoint.y >= 0 ) )
                {
                    firstAngle = atan( anglePoint.y / anglePoint.x ) + 3.1415920f;
                }
                else
                {
                    // third quadrant
                    if( ( anglePoint.x < 0 ) && ( anglePoint.y < 0 ) )
                    {
                        firstAngle = atan( anglePoint.y / anglePoint.x ) + 3.1415920f;
                    }
                    // fourth quadrant
                    else
                    {
                        firstAngle = 6.2831853f - ( atan( anglePoint.y / anglePoint.x ) );
                    }
                }
            }
        }
    }

    d.x = d.x - e.x;
    d.y = ( d.y - e.y );

    f.x = f.x - e.x;
    f.y = ( f.y - e.y );

    e.x = 0.0f;
    e.y = 0.0f;

    float hypTwo = sqrt( ( d.x * d.x ) + ( d.y * d.y ) );
    float cosTwo;
    float sinTwo;

    // if the hyp is 0, a is at the origin. Assume its on the posivite x axis giving
    // cos = 1 and sin = 0.
    float secondAngle = 0.0f;
    if( FloatAlmostEquals(hypTwo, 0.0f) )
    {
        cosTwo = 1.0f;
        sinTwo = 0.0f;
        secondAngle = 3.1415920f;
    }
    else
    {
        cosTwo = d.x/hypTwo;
        sinTwo = d.y/hypTwo;

        // anglePoint holds f after it has been rotated to refelect d being lined up with the x axis.
        anglePoint.x = ( cosTwo * f.x ) + ( sinTwo * f.y );
        anglePoint.y = ( -sinTwo * f.x ) + ( cosTwo * f.y );

        // If the point lies on the y axis (x == 0) then the angle is 90 degrees.
        // this would be a divid by 0 - giving infinity, the atan of which is 90.
        if(FloatAlmostEquals(anglePoint.x, 0.0f) )
        {
            if(FloatAlmostEquals(anglePoint.y, 0.0f) )
            {
                secondAngle = 3.1415920f; // 180 degrees
            }
            else
            {
                if(anglePoint.y > 0 )
                {
                    secondAngle = 1.5707963f; // 90 degrees in radians.
                }
                else
                {
                    secondAngle = 4.7123889f; // y is negative, 270 degrese.
                }
            }
        }
        // point is not on the x axis, there will be no divide by 0.
        // need to suss out what quadrant the point is in.
        // first quadrant
        else
        {
            if( ( anglePoint.x > 0 ) && ( anglePoint.y >= 0 ) )
            {
                secondAngle = atan( anglePoint.y / anglePoint.x );
            }
            else
            {
                // second quadrant
                if( ( anglePoint.x < 0 ) && ( anglePoint.y >= 0 ) )
                {
                    secondAngle = atan( anglePoint.y / anglePoint.x ) + 3.1415920f;
                }
                else
                {
                    // third quadrant
                    if( ( anglePoint.x < 0 ) && ( anglePoint.y < 0 ) )
                    {
                        secondAngle = atan( anglePoint.y / anglePoint.x ) + 3.1415920f;
                    }
                    // fourth quadrant
                    else
                    {
                        secondAngle = 6.2831853f - (atan( anglePoint.y / anglePoint.x ) );
                    }
                }
            }
        }
    }
    //negatate second angle on invert being true.
    if( invert == true )
    {
        secondAngle = secondAngle * -1;
    }

    float kb = 0.5f;
    float eb = 1.0f;
    float bendingCost = kb * pow( fabs( firstAngle - secondAngle ), eb );
    if( bendingCost < 0 )
    {
        bendingCost = bendingCost * -1;
    }
    return bendingCost;
}

////////////////////////////////////////////////////////////////////////////////
//
// CSederberg::timeReassignment
//   Maps the points in the signal from the time warping to the times created in the
//   timewarping.
//
////////////////////////////////////////////////////////////////////////////////

void CSederberg::timeReassignment(CMorphData &a, CMorphData &result)
{
    for ( int i = 0; i < a.m_noFrequencyBands; i++ )
    {
        for ( int j = 0; j < a.m_noBoneTracks; j++ )
        {
            for ( int k = 0; k < a.m_noSamples; k++ )
            {
                result.m_pBandPassArray[i].SignalBone[j].time[k] = a.m_pBandPassArray[i].SignalBone[j].time[k];
            }
        }
    }
}
} // end namespace IE
