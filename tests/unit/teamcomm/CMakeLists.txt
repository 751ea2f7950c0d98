# Unit tests of the team message delivery policy (pure, no DDS).
legged_add_unit_test(teamcomm_mailbox_test SOURCES team_mailbox_test.cpp LIBS legged_teamcomm)
