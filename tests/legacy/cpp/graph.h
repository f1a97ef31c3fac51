// graph.h, as in the thesis's appendix B: CSederberg, the time warp (6.5, 6.6).
// CHANGED: the guard read `#ifdef _GRAPH_H_`, which skips the whole header.
#ifndef _GRAPH_H_
#define _GRAPH_H_

#include "CMorphData.h"
#include "common.h"
#include "bSpline.h"
#include <sstream>

namespace IE
{
struct PATH
{
    bool north;
    bool west;
    float cost;
    MYPOINT coordinates;
    MYPOINT I;
    MYPOINT J;
    PATH * pNextNode;
    PATH * pParent;
};

enum DIRECTION
{
    diagonal = 0,
    west,
    north
};

// The listing's page break repeats the end of the class after stretchingWork;
// the two parts are one class here.
class CSederberg
{
public:
    CSederberg(CMorphData &, CMorphData &, CMorphData & result, float morphStartTime, float morphEndTime);
    // ADDED for the bridge: an empty object, so one grid can be run on its own.
    CSederberg();
    ~CSederberg()
    {
    }
    float    inputPoints();
    float    maximum(float a, float b);
    float    minimum(float a, float b);
    float    crossProduct(MYPOINT a, MYPOINT b);
    float    dotProduct(MYPOINT a, MYPOINT b);

    float    calculateWork(PATH * node);
    void     plotPath();
    void     insertPathNode(PATH * pPreviousNode, PATH * pNewNode);
    float    stretchingWork(MYPOINT a, MYPOINT b, MYPOINT c, MYPOINT d);

    float      bendingWork2(MYPOINT a, MYPOINT b, MYPOINT c, MYPOINT d, MYPOINT e, MYPOINT f);
    PATH *    findNode(int x, int y);
    MYPOINT   average(std::vector<MYPOINT> &value);
    MYPOINT   bSplineEvaluator(std::vector<MYPOINT> &value);
    bSpline   getBSpline(std::vector<MYPOINT> &value);
    void      timeReassignment(CMorphData &a, CMorphData &result);
    void      findOptimalPath();

    int m_AcrossSize;
    int m_DownSize;
    MYPOINT *m_pAcross;
    MYPOINT *m_pDown;

    MYPOINT m_F0;
    MYPOINT m_F1;
    MYPOINT m_B0;
    MYPOINT m_B1;

    MYPOINT m_Q0;
    MYPOINT m_Q1;
    MYPOINT m_Q2;

    float m_d0;
    float m_d1;
    float m_d2;
    int m_NoAcrossPoints;
    int m_NoDownPoints;

    float m_WarpStartTime;
    float m_WarpEndTime;

    std::vector<MYPOINT> m_vOptimalPath;
    std::vector<MYPOINT> m_vPathResult;
    std::vector<MYPOINT> m_vFunctionVector;

    PATH * m_pGridPath;
    PATH * m_pGridEnd;
    PATH * m_pNewPathNode ;

    MYPOINT m_Output;

    // ADDED for the bridge: findOptimalPath clears m_vOptimalPath when it ends;
    // a copy is kept here to be read back.
    std::vector<MYPOINT> m_vLastPath;
};

// CHANGED: `gridInfo`, which plotPath writes the grid's costs to, is not
// declared in the listing (an ofstream elsewhere); here a string stream, so
// nothing is written to disk.
extern std::ostringstream gridInfo;
} // end namespace IE
#endif
