# roam/Consensus of a simulated team (launch/team_sim.launch loads this file into every
# robot's consensus node: /<robot_id>/consensus/...; the launch's topology and mode args
# override the first two). Defaults in code are Table 6.1's but where noted; every value is listed. The
# team itself, ~robots (ids = namespaces, in team order), comes from the launch's robots
# arg, or on real robots from the team file (~team, launch/robot.launch).
topology: full                  # "full", "hierarchical" (groups of 3 under a leader) or "ring" (Fig. 6.8)
mode: collaborative             # "collaborative" (Alg. 7), "egocentric" (eps_p = gamma_q = 0), "frontier" (k_p = 0)

# Map consensus (Alg. 6)
map_local_step: evidence        # "evidence" (the team map a central computer would build) or "gradient" (Alg. 6 as printed)
map_consensus_step: 1.0         # eps_m (Table 6.1: 0.1; README, roam_consensus)
map_gradient_step: 1.0          # alpha_m^(k) = this / (k + 1), gradient only
map_min_change: 0.01            # a leaf is re-sent once a class log-odds moved by more than this
map_log_odds_step: 0.0078125    # log-odds go out as multiples of this (1/128; 0: f32), at most map_min_change
map_full_period: 0              # 0: a map message is full only for a (re)connecting subscriber or a neighbour
                                # that asks (it missed a delta); N: also every Nth
map_publish_period: 5.0         # [s] t_m^pub = t_m^int: a round, on the robots' synchronised clocks; its maps
                                # are integrated ~map_integrate_delay into it (default: half of this)

# Team planning (Alg. 7) and the ledger (Alg. 8)
horizon: 5                      # T
plan_iterations: 20             # k_p
plan_consensus_step: 0.1        # eps_p
plan_gradient_step: 0.1         # alpha_p^(k) = this / (k + 1)
overlap_weight: 0.01            # gamma_q of (6.16)
overlap_distance: 20.0          # [m] d_q
gamma: [1.0, 1.0, 1.0, 0.1, 0.1, 0.1]  # Gamma on [rho; theta]
plan_max_step: 1.0              # [m] longest gradient step of a pose per iteration
plan_publish_period: 1.0        # [s] t_p^pub: ledger and pose
plan_iteration_period: 0.2      # [s] between iterations; every iteration's plan is sent
ready_fraction: 0.3             # thresh_p (Table 6.1: 0.4; README, team.test)
silence_timeout: 5.0            # [s] a robot not heard of for longer is not ready, not counted
plan_timeout: 30.0              # [s] a plan still executing after this counts as finished
frontier_separation: 3.0        # [m] line 1: each robot in team order its best frontier this far from those taken before
row_view_range: 4.0             # [m] how far the own row's views count (RowProgress)
row_done_fraction: 0.2          # ready for the next round while driving once < 20 % of the ground the row would see is unknown
row_ready_remaining: 2.0        # [m] ... or once less than this of the row is left (the next round's 4 s of iterations at 0.5 m/s)

# The network edge
max_map_bytes: 8388608          # larger map messages are dropped (8 MiB)
max_message_bytes: 65536        # larger plan, ledger, pose messages are dropped
peer_prefix: /                  # peer j's topics: <peer_prefix><j>/roam/{map,plan,ledger,pose}_out

# The initial plans (Alg. 7 line 1: Alg. 3 for every robot) and the path through the
# own row, as roam/SsmiPlanner and roam/ViewpointOptimizer (config/exploration.yaml)
objective: ssmi
frontier_min_cells: 5
pose_spacing: 1.0
terminal_cost: 1.0
min_goal_distance: 0.8
max_approach_distance: 8.0
shared_near_range: 1.0
look_around_steps: 3
sensor_type: pinhole
camera_width: 160
camera_height: 120
camera_fov: 1.5184
pattern_columns: 32
pattern_rows: 24
sensor_max_range: 10.0
max_shift: 1.0
