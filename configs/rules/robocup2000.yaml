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
