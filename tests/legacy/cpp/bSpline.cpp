// bSpline.cpp, as in the thesis's appendix B. Changes needed to compile or to
// remove undefined behaviour are marked CHANGED; code rebuilt from a missing
// page is marked RECONSTRUCTED and listed in ../RECONSTRUCTION.md.
#include "bSpline.h"

////////////////////////////////////
//
// BSpline Constructor
// Sets up an empty Bspline by setting the range of influence of each
// subcurve.
//
////////////////////////////////////

bSpline::bSpline()
{
    // we have 4 control points
    // therefore, the knot vector u, is of length 4 - d + 1
    // d is set to 3, to give C2 continuity, and strong local influence
    // hence the knot vector, u, is {0,1,2,3,4,5,6}

    // set the degree of influence each subcurve has on the result.
    m_D = 3;
    m_NoControlPoints = 0;

    // initialize knot vector ( n + d + 1 )
    for( int j = 0; j<m_D; j++)
    {
        m_Knot.push_back(j);
    }

    m_U = 0.0f;
}

////////////////////////////////////
//
// bSpline::CoxDeBoor
// The recursive function in a Bspline. Calculates a point on the
// Bspline curve
//
////////////////////////////////////

float bSpline::CoxDeBoor(int k, int d, float u)
{
    // CHANGED: knot reads are checked (the original indexes the vector unchecked).
    if( k < 0 || k + d >= (int)m_Knot.size() ) IE::out_of_bounds("bSpline::CoxDeBoor knot", k + d, (long)m_Knot.size());
    if( d == 1 )
    {
        if ( ( u >= m_Knot[k] ) && ( u < m_Knot[k+1] ) )
        {
            return 1.0f;
        }
        // RECONSTRUCTED from here (the rest of the function is on a missing page):
        // the Cox-de Boor recursion of order d (d == 1: the box on [u_k, u_k+1)).
        return 0.0f;
    }
    else
    {
        float left = ( ( u - m_Knot[k] ) / ( m_Knot[k + d - 1] - m_Knot[k] ) ) * CoxDeBoor(k, d - 1, u);
        float right = ( ( m_Knot[k + d] - u ) / ( m_Knot[k + d] - m_Knot[k + 1] ) ) * CoxDeBoor(k + 1, d - 1, u);
        return left + right;
    }
}

// RECONSTRUCTED: declared, never defined nor called (the page is missing); empty.
void bSpline::getBSpline() {}

/////////////////////////////////////////////////////////////////
//
// bSpline::enterControlPoint
//      Puts a new control point into the ControlPoints Vector before a BSpline
//      is calculated.
//
//
/////////////////////////////////////////////////////////////////

void  bSpline::enterControlPoint(MYPOINT a)
{
    m_ControlPoints.push_back(a);
    m_NoControlPoints++;

    // need to adjust the knot vector -> n + d + 1;
    // n = m_NoControlPoints - 1;
    // n + d + 1 = m_NoControlPoints - 1 + d + 1
    // this gives m_NoControlPoints + d
    m_Knot.push_back(m_NoControlPoints + m_D - 1);
}

/////////////////////////////////////////////////////////////////
//
// bSpline::getUResult
//      Takes in a U-value and returns a point on the Bspline corresponding to
//      that U-value.
//
//
/////////////////////////////////////////////////////////////////

MYPOINT bSpline::getUResult(float u)
{
    MYPOINT pointOnSpline;
    pointOnSpline.x = 0.0f;
    pointOnSpline.y = 0.0f;
    for( int j = 0; j < m_NoControlPoints; j++)
    {
        pointOnSpline.x = pointOnSpline.x + m_ControlPoints[j].x * CoxDeBoor(j, m_D, u);
        pointOnSpline.y = pointOnSpline.y + m_ControlPoints[j].y * CoxDeBoor(j, m_D, u);
    }
    return pointOnSpline;
}

/////////////////////////////////////////////////////////////////
//
// bSpline::getNoControlPoints
//      Returns the number of control points for the BSpline.
//
//
/////////////////////////////////////////////////////////////////

int bSpline::getNoControlPoints()
{
    return m_NoControlPoints;
}
