// Lead as in potentials/lead.sphgran, for tests that use the physics headers directly.
#ifndef SPHGRAN_TEST_LEAD_MATERIAL_H
#define SPHGRAN_TEST_LEAD_MATERIAL_H

#include "sphgran_material.h"

inline SPHGRAN::Material lead_material()
{
    SPHGRAN::Material m;
    m.rho0  = 11340.0;
    m.c0    = 1190.0;
    m.S     = 1.8;
    m.Gamma = 2.0;
    m.G     = 5.6e9;
    m.E     = 16e9;
    return m;
}

#endif
