// ParaWalkParams: the request PWalk executes (seed appendix "ParaWalk
// Documentation", "Parameter Description" and the per-walk tables).
//
// CONTRACT
//   - Fields keep the seed's own units (cm per step, degrees, mm, 8 ms
//     frames), suffixed; PWalk converts them to SI at its boundary
//     (DESIGN section 5).
//   - A default-constructed ParaWalkParams is the trot (WalkType::kTrot) standing
//     request with no head action, and passes validate().
//   - The factories mirror the seed's makeParaWalk/makeParaHead overloads.
//     The appendix's 12-argument list has no PG, so that form takes PG from
//     the walk type's table; the full form carries PG as in the seed's own
//     example call makeParaWalk(0,4,0,0,65,73,97,16,19,33,20,-35,20,1,1,2,0).
//   - validate() is the only gate: it returns an error naming the field
//     ("pg: 63 is not a positive multiple of 5") and never throws. Leg fields
//     are checked only for the two gaits; the kick and the
//     head-only type (the seed's 1000) ignore them ("can be set to 0"), so they are only
//     required to be finite there.
//
// PHYSICAL RANGES accepted by validate() (beyond them the ERS-110 legs of
// DESIGN section 8, reach 135 mm front / 141 mm rear, cannot hold a stance):
//   forward_cm  [-10, 10]     left_cm [-8, 8]      turn_ccw_deg [-60, 60]
//   pg          5, 10, ... 500 (PG/5 frames up, 3PG/5 back, PG/5 down)
//   hf_mm       [30, 130]     hb_mm   [30, 140]
//   hdf_mm, hdb_mm (0, 50]
//   ffo_mm, bfo_mm [-80, 80]  fso_mm, bso_mm [-30, 80]
//   head_type   0 none, 1 relative, 2 absolute, 3 absolute in equal steps
//   tilt_deg, pan_deg [-360, 360] (targets are clamped to the head limits)
//   mouth_deg   [-90, 90]
// The stroke these ask for may still be out of a leg's reach; IK clamps it
// (common/body/leg_kinematics.h), it is not refused here.
#pragma once

#include "common/core/status.h"
#include "common/core/walk_type.h"

namespace legged::robot::pwalk {

// The seed's hType values.
enum HeadType : int {
  kHeadNone = 0,
  kHeadRelative = 1,       // add tilt/pan to the current head, spread over 5 frames
  kHeadAbsolute = 2,       // go to tilt/pan in the first frame
  kHeadAbsoluteSteps = 3,  // go to tilt/pan in 5 equal increments
};

struct ParaWalkParams {
  WalkType walk_type = WalkType::kTrot;
  double forward_cm = 0.0;    // per step (half locus cycle); back is negative
  double left_cm = 0.0;       // per step; right is negative
  double turn_ccw_deg = 0.0;  // per step; clockwise is negative
  int pg = 80;                // frames (8 ms) on the ground per step
  double hf_mm = 100.0;       // shoulder joint above the ground
  double hb_mm = 120.0;       // hip joint above the ground
  double hdf_mm = 15.0;       // front paw lift
  double hdb_mm = 18.0;       // rear paw lift
  double ffo_mm = 25.0;       // front paw home, forward of shoulder ground
  double fso_mm = 20.0;       // front paw home, out from shoulder ground
  double bfo_mm = -25.0;      // rear paw home, forward of hip ground
  double bso_mm = 20.0;       // rear paw home, out from hip ground
  int head_type = kHeadNone;
  double tilt_deg = 0.0;   // up positive
  double pan_deg = 0.0;    // left positive
  double mouth_deg = 0.0;  // 0 closed
};

// The appendix table defaults of a walk type, with zero motion and no head
// action. Fast trot and trot have tables; the kick and head-only types take
// the trot stance (their leg fields have no effect).
ParaWalkParams default_params(WalkType walk_type);

// makeParaWalk(Forward, Left, turnCCW): trot defaults, no head movement.
ParaWalkParams make_para_walk(double forward_cm, double left_cm, double turn_ccw_deg);

// makeParaHead(hType, tilt, pan): head only (WalkType::kHeadOnly, the seed's 1000); the legs go on
// with the current walk and rest at its last home position when it ends.
ParaWalkParams make_para_head(int head_type, double tilt_deg, double pan_deg);

// makeParaWalk(walkType, Forward, Left, turnCCW, hF, hB, hdF, hdB, ffO, fsO,
// bfO, bsO): PG from the walk type's table, head not used.
ParaWalkParams make_para_walk(WalkType walk_type, double forward_cm, double left_cm, double turn_ccw_deg, double hf_mm,
                              double hb_mm, double hdf_mm, double hdb_mm, double ffo_mm, double fso_mm, double bfo_mm,
                              double bso_mm);

// The full form, in the seed's argument order.
ParaWalkParams make_para_walk(WalkType walk_type, double forward_cm, double left_cm, double turn_ccw_deg, int pg,
                              double hf_mm, double hb_mm, double hdf_mm, double hdb_mm, double ffo_mm, double fso_mm,
                              double bfo_mm, double bso_mm, int head_type, double tilt_deg, double pan_deg,
                              double mouth_deg);

// Ok, or the first problem as "<field>: <value> <what is wrong>".
Status validate(const ParaWalkParams& p);

}  // namespace legged::robot::pwalk
