# Rules of the RoboCup 2000 Sony legged robot league as the referee runs
# them (referee/rules/referee_core.h). Seconds of simulated time; every
# duration is rounded to whole 40 ms ticks.
#
# Seed section 1.2: "Each team in the robot soccer match consists of three
# robots with the matches consisting of two 10-minute halves."
half_s: 600                  # seed 1.2: two 10-minute halves
# Not in the seed's text (the referee placed the robots by hand in 2000);
# assumed, short so simulated matches spend their time playing:
ready_s: 2.0                 # READY: robots placed at kick-off positions
set_s: 1.0                   # SET: robots stand still before the whistle
half_time_s: 0.0             # simulated break between the halves
goal_celebration_s: 1.0      # clock stopped after a goal, before READY
inactive_after_ticks: 25     # one second of unanswered ticks -> inactive
switch_ends_at_half: true    # teams change goals for the second half
auto_start: true             # leave INITIAL at once (false: wait for a start command)

# Fouls and stoppages. Seed 1.2.2: "only one defender allowed in the region
# in front of each goal"; seed 8.1.1: robots "overlap their legs and lock
# together ... they can take a long time to separate". The numbers are not
# in the seed; assumed. A zero time disables the rule.
stuck_ball_s: 10.0           # ball made no progress this long: dropped at the nearest neutral spot
stuck_ball_progress_m: 0.10  # (neutral spots: centre and (+-L/4, +-W/4), referee_core.h)
penalty_s: 30.0              # a penalised robot leaves the field this long (game time)
illegal_defender: true       # a second defender in its own penalty region is penalised
locked_s: 3.0                # robots of different teams locked this long are separated:
locked_distance_m: 0.30      #   centres closer than this,
locked_move_m: 0.05          #   each staying within this of where the lock began;
separate_m: 0.20             #   each is put this far from their midpoint
