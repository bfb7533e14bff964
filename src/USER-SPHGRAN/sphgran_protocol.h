/* -*- c++ -*- ----------------------------------------------------------
   LAMMPS - Large-scale Atomic/Molecular Massively Parallel Simulator
   https://www.lammps.org/, Sandia National Laboratories
   LAMMPS development team: developers@lammps.org

   Copyright (2003) Sandia Corporation.  Under the terms of Contract
   DE-AC04-94AL85000 with Sandia Corporation, the U.S. Government retains
   certain rights in this software.  This software is distributed under
   the GNU General Public License.

   See the README file in the top-level LAMMPS directory.
------------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   Contributing authors: the USER-SPHGRAN developers
   USER-SPHGRAN: SPH disks for granular packings (2D).
   The cyclic compression protocol of IMECE2016-67553: each cycle compresses
   at constant wall speed through the amplitude, holds, expands back, holds.
------------------------------------------------------------------------- */

#ifndef LMP_SPHGRAN_PROTOCOL_H
#define LMP_SPHGRAN_PROTOCOL_H

#include <cmath>

namespace SPHGRAN {

struct CyclicProtocol {
  double amplitude = 0.0;    // wall travel per half cycle (m)
  double speed = 0.0;        // wall speed while moving (m/s)
  double hold = 0.0;         // duration of each hold (s)
  int cycles = 0;

  enum Stage {
    BEFORE = 0,
    COMPRESS = 1,
    HOLD_COMPRESSED = 2,
    EXPAND = 3,
    HOLD_EXPANDED = 4,
    DONE = 5
  };
  struct State {
    double displacement = 0.0, velocity = 0.0;    // inward travel and its rate
    int cycle = 0, stage = BEFORE;                // cycle counts from 1
  };

  double travel_time() const { return amplitude / speed; }
  double period() const { return 2.0 * (travel_time() + hold); }
  double duration() const { return cycles * period(); }

  State at(double time) const
  {
    State s;
    if (time < 0.0) return s;
    if (time >= duration()) {
      s.cycle = cycles + 1;
      s.stage = DONE;
      return s;
    }
    const int k = static_cast<int>(std::floor(time / period()));
    double t = time - k * period();
    s.cycle = k + 1;
    const double travel = travel_time();
    if (t < travel) {
      s.stage = COMPRESS;
      s.displacement = speed * t;
      s.velocity = speed;
    } else if ((t -= travel) < hold) {
      s.stage = HOLD_COMPRESSED;
      s.displacement = amplitude;
    } else if ((t -= hold) < travel) {
      s.stage = EXPAND;
      s.displacement = amplitude - speed * t;
      s.velocity = -speed;
    } else {
      s.stage = HOLD_EXPANDED;
    }
    return s;
  }
};

}    // namespace SPHGRAN

#endif
