// bSpline.h, as in the thesis's appendix B.
#ifndef BSPLINE_H_
#define BSPLINE_H_
#include "common.h"

class bSpline
{
public:
    bSpline();
    ~bSpline() {};
    float CoxDeBoor(int k, int d, float u);
    void getBSpline();
    void enterControlPoint(MYPOINT a);
    MYPOINT getUResult(float u);
    int getNoControlPoints();

private:
    float m_U;
    MYPOINT m_First;
    MYPOINT m_Second;
    std::vector<int> m_Knot;
    std::vector<MYPOINT> m_ControlPoints;
    int m_NoControlPoints;
    int m_D;
};

#endif
