# RoboCup 2000, Sony legged robot league, Melbourne (seed chapter 10), as
# referee/tournament/ runs it (tournament_def.h). Teams are team-config
# names (configs/teams/<name>.yaml).
display_name: RoboCup 2000 Sony Legged League

# The draw, the lots and every match seed derive from this. 2258 is chosen
# because this project's draw (referee/tournament/draw.cpp) then gives the
# seed's own pool C (UNSW, McGill, Essex) and a bracket in which the seed's
# knockout path is possible: UNSW (C1) v Humboldt (D2) in the quarter-final,
# CMU (A1) in the semi-final, LRP (D1) in the final.
seed: 2258

half_s: 600                 # seed 1.2: two 10-minute halves

points: {win: 3, draw: 1, loss: 0}   # seed 10: 3 for a win, 1 for a draw

# Seed 10, in the seed's order: CM Pack'00 (CMU), Les 3 Mousquetaires (LRP),
# Baby Tigers (Osaka), ARAIBO (Tokyo), UNSW United, UPennalizers, McGill,
# Humboldt Heroes, Team Sweden, RoboMutts (Melbourne), SPQR (Rome), Essex
# Rovers.
teams: [cmu, lrp, osaka, tokyo, unsw, upenn, mcgill, humboldt, sweden, melbourne, spqr, essex]

# Seed 10: "Each of the 4 top placed teams were ensured to be in different
# pools, and each of the 3 new teams were also ensured of being in different
# pools."
#
# ASSUMPTION (the seed names neither set). Top four of RoboCup 1999: the
# seed says only that UNSW were runners-up (1.2). We take LRP as 1999
# champion, CMU third and Osaka (Baby Tigers) fourth; the first three we
# believe are right, the fourth is the least certain.
top_seeds: [lrp, unsw, cmu, osaka]
# ASSUMPTION. New teams of 2000: the seed says 9 teams in 1999 and 12 in
# 2000 (1.2). The seed's pool C held UNSW, McGill and Essex, so McGill and
# Essex cannot both be new (new teams were kept apart). We take McGill as a
# 1999 team and RoboMutts (Melbourne, the host), SPQR and Essex as new.
new_teams: [melbourne, spqr, essex]

# Seed 10.1.2: "Essex were unable to compete in this match [v UNSW] due to
# technical difficulties". Modelled as a forfeit of that one match only:
# UNSW win it forfeit_goals-0 and Essex lose it; Essex's match with McGill
# is played. (Against a team outside Essex's pool, a forfeit has no effect.)
#
# The seed's pool C table reads UNSW 6, McGill 2, Essex 1. UNSW 6 fits two
# wins at 3/1/0. McGill 2 does not: McGill lost 14-0 to UNSW, and one more
# match can give 0, 1 or 3 points, never 2. So the seed's figures cannot all
# be 3/1/0 points; we model the 3/1/0 rule the seed's text states, not the
# table, and McGill v Essex is decided by play (a draw there would give
# UNSW 6, McGill 1, Essex 1).
forfeits:
  essex: {against: [unsw]}
forfeit_goals: 3            # a forfeit is recorded as 3-0 (assumed)

# A drawn knockout match: five penalty kicks each, then sudden death
# (assumed; the seed does not say how drawn knockout matches were decided).
max_sudden_death_rounds: 50
