# One robot's entry of the planning ledger (Alg. 8, roam_consensus/ledger.h). Only that
# robot writes it; the others relay it; per robot the entry of the larger
# (epoch, sequence) wins.

uint8 BUSY=0      # executing its last plan (or not started): not ready
uint8 READY=1     # finished its last plan, waiting for a round
uint8 PLANNING=2  # running Alg. 7 for its round

# The writer's incarnation (its start time in ns): a restarted robot's entries win.
uint64 epoch
# Increases with every change and every publication of the writer.
uint64 sequence
# The round the robot is ready for, is planning, or last planned.
uint64 round
# BUSY, READY or PLANNING.
uint8 status
