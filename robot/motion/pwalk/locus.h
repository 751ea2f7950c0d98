// The rectangular paw locus (seed section 6.2.2-6.2.4; appendix "Locus of
// Paw Positions", "Start & End Positions of Locus on Ground", "Positions
// Around Paw Locus", "Source Code Outline"). Derivation: LOCUS.md.
//
// STROKE: in one step (half a locus cycle, PG frames) the body moves
// forward F, left S and turns T. A leg's joint then moves, in the body frame,
//   D = (F - T y_j, S + T x_j)
// (forward and sideways motion plus the turn's tangential displacement T r
// at the joint (x_j, y_j) on the circle through the joints; the seed treats
// the turn "as mm"). The paw, fixed on the ground, must move -D relative to
// the body, so the ground stroke runs from touchdown = home + D/2 to
// liftoff = home - D/2, with home = (ffO, fsO) for a front leg and (bfO, bsO)
// for a rear one, D's sideways part taken out from the body side.
//
// TIMING: the leg's counter t (the seed's step_, 1..2PG, with 2PG = 0) is
// in frames. t = 0 is the middle of the ground stroke ("home" on the
// ground), t = PG the middle of the top edge ("home" in the air):
//   ground  t in [-PG/2, PG/2]           PG frames, constant speed |D| / PG
//   up      PGH = PG/5 frames            at liftoff, h 0 -> lift
//   back    PGR = 3PG/5 frames           liftoff -> touchdown at h = lift
//   down    PGH frames                   at touchdown, h lift -> 0
// so the ground stroke lasts as long as the other three edges together and
// the body moves at a constant speed; PG must be a multiple of 5 for the
// edges to fall on frames.
//
// CANTER (walk type 0): both joint heights rise and fall by
// kCanterAmplitudeMm sin(2 pi t / PG), one period per step, zero at the
// home positions: 10 mm peak to peak, in step with the trot. Pure.
#pragma once

#include "common/body/body_geometry.h"

namespace legged::robot::pwalk {

constexpr double kCanterAmplitudeMm = 5.0;  // 10 mm peak to peak

// One step's body motion in mm and radians.
struct StepMotion {
  double forward_mm = 0.0;
  double left_mm = 0.0;
  double turn_ccw_rad = 0.0;
};

// A leg's locus: the ground stroke's ends in the leg's ground frame (h = 0)
// and the lift height of the top edge.
struct PawLocus {
  body::GroundPointMm touchdown;
  body::GroundPointMm liftoff;
  double lift_mm = 0.0;
};

enum class LocusEdge { kGround, kUp, kBack, kDown };

inline int frames_up(int pg) { return pg / 5; }        // PGH
inline int frames_back(int pg) { return 3 * pg / 5; }  // PGR

PawLocus make_paw_locus(int leg, const StepMotion& motion, double home_f_mm, double home_s_mm, double lift_mm);

// Which edge the counter t (frames, any integer or fraction; taken mod 2PG)
// is on. The corners belong to the ground stroke.
LocusEdge locus_edge(int pg, double t_frames);

// The paw's ground point at counter t.
body::GroundPointMm locus_point(const PawLocus& locus, int pg, double t_frames);

// The canter's height offset at counter t.
double canter_offset_mm(int pg, double t_frames);

}  // namespace legged::robot::pwalk
