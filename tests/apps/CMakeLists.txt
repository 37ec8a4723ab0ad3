# SPDX-License-Identifier: MIT
# The apps' contract, checked on the built binaries: --help, exit codes 0/1/2, messages on
# stderr only, and no output file left behind on error.
set(CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check-app.sh)
set(DATA ${PROJECT_SOURCE_DIR}/data)
set(BAD ${PROJECT_SOURCE_DIR}/tests/data/bad)
set(WORK ${CMAKE_CURRENT_BINARY_DIR}/work)

# cspace_app_test(NAME CHECK_ARGS... -- COMMAND ARGS...)
function(cspace_app_test name)
  add_test(NAME app.${name} COMMAND ${CHECK} --cd ${WORK}/${name} ${ARGN})
endfunction()

set(CONVERT $<TARGET_FILE:cspace-convert>)
cspace_app_test(convert.help --exit 0 --stdout "Usage" --stdout "--svg" -- ${CONVERT} --help)
cspace_app_test(convert.no_input --exit 2 --stderr "IN is required" -- ${CONVERT})
cspace_app_test(convert.unknown_option --exit 2 --empty-stdout -- ${CONVERT} ${DATA}/env1.scene --frobnicate)
cspace_app_test(convert.bad_format_name --exit 2 --empty-stdout -- ${CONVERT} ${DATA}/env1.scene --to dxf)
cspace_app_test(convert.missing_file --exit 1 --empty-stdout --absent out.scene --absent out.svg
  --stderr "nope.scene:1:1: error: cannot open file: No such file or directory"
  -- ${CONVERT} nope.scene -o out.scene --svg out.svg)
cspace_app_test(convert.bad_input_writes_nothing --exit 1 --empty-stdout
  --absent out.poly --absent out.svg
  --stderr "self-intersecting.scene:3:14: error: polygon 'bow' is not simple"
  -- ${CONVERT} ${BAD}/self-intersecting.scene -o out.poly --svg out.svg)
cspace_app_test(convert.bad_poly_counts --exit 1 --empty-stdout --absent out.scene
  --stderr "count-mismatch.poly:5:1: error: more polygons than the counts on line 2 announce"
  -- ${CONVERT} ${BAD}/count-mismatch.poly -o out.scene)
cspace_app_test(convert.unwritable_output --exit 1 --empty-stdout
  --stderr "cannot write /nonexistent-dir/out.scene"
  -- ${CONVERT} ${DATA}/env1.scene -o /nonexistent-dir/out.scene)
cspace_app_test(convert.scene_to_poly --exit 0 --exists env2.poly --empty-stdout
  -- ${CONVERT} ${DATA}/env2.scene -o env2.poly)
# A MovingAI grid as an exact polygon map: bounds and merged rectangles; a bad map writes nothing.
cspace_app_test(convert.map_to_poly --exit 0 --exists arena.poly --empty-stdout
  -- ${CONVERT} ${CMAKE_CURRENT_SOURCE_DIR}/../data/movingai/arena.map -o arena.poly)
cspace_app_test(convert.map_to_scene_stdout --exit 0 --stdout "bounds 0 0 49 49" --stdout "rect O1 "
  -- ${CONVERT} ${CMAKE_CURRENT_SOURCE_DIR}/../data/movingai/arena.map)
cspace_app_test(convert.map_from_option --exit 0 --stdout "bounds 0 0 49 49"
  -- ${CONVERT} ${CMAKE_CURRENT_SOURCE_DIR}/../data/hard/arena-bom-crlf.map --from map)
cspace_app_test(convert.to_wkt_stdout --exit 0 --stdout "POLYGON ((3 3, 4 3, 4 7, 3 7, 3 3))"
  -- ${CONVERT} ${DATA}/env1.scene --to wkt)
cspace_app_test(convert.svg_only --exit 0 --empty-stdout --xml env1.svg
  -- ${CONVERT} ${DATA}/env1.scene --svg env1.svg)
cspace_app_test(convert.from_override --exit 0 --stdout "rect P1 0 0 1 1"
  -- ${CONVERT} ${PROJECT_SOURCE_DIR}/tests/data/square.txt --from wkt)

set(OVERLAP $<TARGET_FILE:cspace-overlap>)
cspace_app_test(overlap.help --exit 0 --stdout "Usage" --stdout "--thetas" -- ${OVERLAP} --help)
cspace_app_test(overlap.narrow_gap --exit 0 --stdout "closed passage" --stdout "overlapping (area 4.55)"
  -- ${OVERLAP} ${DATA}/narrow-gap.scene)
cspace_app_test(overlap.robot_rect_exact --exit 0 --stdout "touching  closed passage (zero clearance)"
  -- ${OVERLAP} ${DATA}/passages.scene --robot-rect 1 0.5)
cspace_app_test(overlap.thetas --exit 0 --stdout "open at 90, 270" --stdout "closed at every heading"
  -- ${OVERLAP} ${DATA}/passages.scene --thetas 4)
cspace_app_test(overlap.json --exit 0 --stdout "\"closed_passages\": 1" --stdout "\"contact\": \"overlapping\""
  -- ${OVERLAP} ${DATA}/narrow-gap.scene --json)
cspace_app_test(overlap.svg_and_wkt --exit 0 --xml gap.svg --exists gap.wkt
  -- ${OVERLAP} ${DATA}/narrow-gap.scene --svg gap.svg --wkt gap.wkt)
cspace_app_test(overlap.second_output_fails --exit 1 --empty-stdout --absent ok.svg --stderr "cannot write /nonexistent-dir/x.wkt"
  -- ${OVERLAP} ${DATA}/passages.scene --svg ok.svg --wkt /nonexistent-dir/x.wkt)
cspace_app_test(overlap.theta_and_thetas --exit 2 --empty-stdout -- ${OVERLAP} ${DATA}/env1.scene --theta 5 --thetas 4)
cspace_app_test(overlap.robot_and_rect --exit 2 --empty-stdout
  -- ${OVERLAP} ${DATA}/env1.scene --robot ${DATA}/robots/box.scene --robot-rect 1 1)
cspace_app_test(overlap.rect_not_positive --exit 2 --empty-stdout --stderr "must be positive"
  -- ${OVERLAP} ${DATA}/env1.scene --robot-rect 0 1)
cspace_app_test(overlap.rect_not_a_number --exit 2 --empty-stdout --stderr "'wide' is not a number"
  -- ${OVERLAP} ${DATA}/env1.scene --robot-rect wide 1)
cspace_app_test(overlap.robot_file_without_robot --exit 1 --empty-stdout --absent out.svg
  --stderr "env2.scene:1:1: error: the file has no 'robot' statement"
  -- ${OVERLAP} ${DATA}/env1.scene --robot ${DATA}/env2.scene --svg out.svg)
cspace_app_test(overlap.bad_scene_writes_nothing --exit 1 --empty-stdout --absent out.svg --absent out.wkt
  --stderr "self-intersecting.scene:3:14: error:"
  -- ${OVERLAP} ${BAD}/self-intersecting.scene --svg out.svg --wkt out.wkt)

set(VISGRAPH $<TARGET_FILE:visgraph>)
cspace_app_test(visgraph.help --exit 0 --stdout "Usage" --stdout "--method" -- ${VISGRAPH} --help)
cspace_app_test(visgraph.env1 --exit 0 --stdout "length: 11.683238505927559" --stdout "path: (1, 1) (4, 3) (6, 7) (9, 9)"
  -- ${VISGRAPH} ${DATA}/env1.scene)
cspace_app_test(visgraph.env1_reduced_dijkstra --exit 0 --stdout "length: 11.683238505927559" --stdout "graph: reduced"
  -- ${VISGRAPH} ${DATA}/env1.scene --engine graph --method reduced --search dijkstra)
cspace_app_test(visgraph.env1_naive --exit 0 --stdout "length: 11.683238505927559" --stdout "12 vertices, 40 edges"
  -- ${VISGRAPH} ${DATA}/env1.scene --engine graph --method naive)
cspace_app_test(visgraph.env1_mesh --exit 0 --stdout "length: 11.683238505927559" --stdout "mesh: 12 vertices, 14 triangles, pinches open"
  --stdout "search: polyanya" -- ${VISGRAPH} ${DATA}/env1.scene)
cspace_app_test(visgraph.graph_options_need_the_graph --exit 2 --empty-stdout --stderr "give --engine graph"
  -- ${VISGRAPH} ${DATA}/env1.scene --method naive)
# Start and goal that see each other: the line-of-sight walk answers, unless turned off.
cspace_app_test(visgraph.line_of_sight --exit 0 --stdout "length: 8" --stdout "path: (1, 1) (9, 1)"
  --stdout "search: line of sight" --stdout "3 triangles crossed" -- ${VISGRAPH} ${DATA}/env1.scene --start 1 1 --goal 9 1)
cspace_app_test(visgraph.no_line_of_sight --exit 0 --stdout "length: 8" --stdout "search: polyanya" --stdout "expanded 3, generated 5"
  -- ${VISGRAPH} ${DATA}/env1.scene --start 1 1 --goal 9 1 --no-line-of-sight)
# Start and goal in different parts: no search, and no claim that the start is the goal.
cspace_app_test(visgraph.different_parts --exit 0 --stdout "no path: " --stdout "search: none"
  --stdout-lacks "the start is the goal" -- ${VISGRAPH} ${CMAKE_CURRENT_SOURCE_DIR}/../data/mesh/split.scene --start 1 0.5 --goal 1 3.5)
cspace_app_test(visgraph.no_line_of_sight_needs_the_mesh --exit 2 --empty-stdout --stderr "the mesh engine's"
  -- ${VISGRAPH} ${DATA}/env1.scene --engine graph --no-line-of-sight)
# Pinches: two squares meeting at a corner; straight through the corner, or round a square.
cspace_app_test(visgraph.pinches_open --exit 0 --stdout "length: 1.4142135623730951"
  -- ${VISGRAPH} ${DATA}/pinch.scene)
cspace_app_test(visgraph.pinches_closed --exit 0 --stdout "length: 3.414213562373095" --stdout "pinches closed"
  -- ${VISGRAPH} ${DATA}/pinch.scene --pinches closed)
cspace_app_test(visgraph.pinches_closed_graph --exit 0 --stdout "length: 3.414213562373095" --stdout "pinches closed"
  -- ${VISGRAPH} ${DATA}/pinch.scene --pinches closed --engine graph)
# Many queries on one build: a line per query, a summary on stderr, JSON in input order.
cspace_app_test(visgraph.queries --exit 0 --stdout "11.683238505927559 " --stdout "none "
  --stderr "visgraph: 4 queries, median" --stderr "memory"
  -- ${VISGRAPH} ${DATA}/env1.scene --queries ${CMAKE_CURRENT_SOURCE_DIR}/../data/env1.queries)
cspace_app_test(visgraph.queries_graph --exit 0 --stdout "11.683238505927559 " --stderr "graph: sweep"
  -- ${VISGRAPH} ${DATA}/env1.scene --engine graph --queries ${CMAKE_CURRENT_SOURCE_DIR}/../data/env1.queries)
cspace_app_test(visgraph.queries_bad_line --exit 1 --empty-stdout --stderr "bad.queries:3:5: error: expected four numbers 'sx sy gx gy', got 3"
  -- ${VISGRAPH} ${DATA}/env1.scene --queries ${CMAKE_CURRENT_SOURCE_DIR}/../data/queries/bad.queries)
cspace_app_test(visgraph.queries_not_a_number --exit 1 --empty-stdout --stderr "not-a-number.queries:2:3: error:"
  -- ${VISGRAPH} ${DATA}/env1.scene --queries ${CMAKE_CURRENT_SOURCE_DIR}/../data/queries/not-a-number.queries)
cspace_app_test(visgraph.queries_and_start --exit 2 --empty-stdout --stderr "drop --start and --goal"
  -- ${VISGRAPH} ${DATA}/env1.scene --queries ${CMAKE_CURRENT_SOURCE_DIR}/../data/env1.queries --start 1 1)
cspace_app_test(visgraph.box_robot --exit 0 --stdout "C-space mode at 0 degrees" --stdout "(4.5, 2.75)" --xml box.svg
  -- ${VISGRAPH} ${DATA}/env1.scene --robot ${DATA}/robots/box.scene --svg box.svg --show-graph)
cspace_app_test(visgraph.poly --exit 0 --stdout "path: (0.5, 11) (2.5, 8) (4, 4) (11, 0.5)"
  -- ${VISGRAPH} ${DATA}/l-room.poly --start 0.5 11 --goal 11 0.5)
cspace_app_test(visgraph.wkt --exit 0 --stdout "length: 11.683238505927559"
  -- ${VISGRAPH} ${DATA}/obstacles.wkt --start 1 1 --goal 9 9)
cspace_app_test(visgraph.one_thread --exit 0 --stdout "length: 11.683238505927559" -- ${VISGRAPH} ${DATA}/env1.scene --engine graph --threads 1)
cspace_app_test(visgraph.json --exit 0 --stdout "\"status\": \"found\"" --stdout "\"astar\":"
  -- ${VISGRAPH} ${DATA}/env2.scene --engine graph --json)
cspace_app_test(visgraph.json_mesh --exit 0 --stdout "\"status\": \"found\"" --stdout "\"triangles\":" --stdout "\"expanded\":"
  -- ${VISGRAPH} ${DATA}/env2.scene --json)
cspace_app_test(visgraph.start_in_obstacle --exit 1 --empty-stdout --absent out.svg
  --stderr "start (3.5, 4) is inside obstacle 'A'"
  -- ${VISGRAPH} ${DATA}/env1.scene --start 3.5 4 --svg out.svg)
cspace_app_test(visgraph.goal_outside --exit 1 --empty-stdout --stderr "goal (11, 5) is outside the free region"
  -- ${VISGRAPH} ${DATA}/env1.scene --goal 11 5)
cspace_app_test(visgraph.cspace_start_blocked --exit 1 --empty-stdout --stderr "inside the C-obstacle of 'left'"
  -- ${VISGRAPH} ${DATA}/narrow-gap.scene --robot-rect 1 0.5 --start 1.6 5)
cspace_app_test(visgraph.no_start --exit 2 --empty-stdout --stderr "has no start or goal"
  -- ${VISGRAPH} ${DATA}/l-room.poly)
cspace_app_test(visgraph.bad_method --exit 2 --empty-stdout -- ${VISGRAPH} ${DATA}/env1.scene --method fast)
cspace_app_test(visgraph.bad_start_number --exit 2 --empty-stdout --stderr "'x' is not a number"
  -- ${VISGRAPH} ${DATA}/env1.scene --start x 1)
cspace_app_test(visgraph.unreachable --exit 0 --stdout "no path"
  -- ${VISGRAPH} ${CMAKE_CURRENT_SOURCE_DIR}/../data/ring.scene)

set(GRID $<TARGET_FILE:cspace-grid>)
set(MAI ${PROJECT_SOURCE_DIR}/tests/data/movingai)
cspace_app_test(grid.help --exit 0 --stdout "Usage" --stdout "audit" -- ${GRID} --help)
cspace_app_test(grid.no_subcommand --exit 2 --empty-stdout -- ${GRID})
cspace_app_test(grid.scen_arena --exit 0 --stdout "solved: 160" --stdout "mismatches: 0" -- ${GRID} scen ${MAI}/arena.map.scen)
cspace_app_test(grid.scen_inadmissible --exit 1 --stdout "mismatches:" --stdout "expected"
  -- ${GRID} scen ${MAI}/arena.map.scen --heuristic manhattan)
cspace_app_test(grid.audit_all --exit 0 --stdout "euclidean                    uniform   8  NO"
  --stdout "chebyshev                    uniform   8  yes        0  yes"
  -- ${GRID} audit ${MAI}/arena.map --goal 24 24 --all)
cspace_app_test(grid.audit_json --exit 0 --stdout "\"admissible\": false"
  -- ${GRID} audit ${MAI}/arena.map --goal 24 24 --heuristic euclidean --cost uniform --json)
cspace_app_test(grid.plan_svg --exit 0 --stdout "cost: 24.384776310850235" --stdout "length: 20 cells"
  --stdout "settings: 8-connected, octile costs, corner cutting off, astar with heuristic octile" --stdout "path: (1, 11) (2, 11)" --xml plan.svg
  -- ${GRID} plan ${MAI}/arena.map --start 1 11 --goal 20 24 --svg plan.svg)
cspace_app_test(grid.plan_scene --exit 0 --stdout "map:" --stdout "cost:"
  -- ${GRID} plan ${DATA}/env1.scene --cell 0.5 --start 1 17 --goal 17 1)
cspace_app_test(grid.plan_blocked_start --exit 1 --empty-stdout --absent plan.svg --stderr "start (0, 0) is blocked"
  -- ${GRID} plan ${MAI}/arena.map --start 0 0 --goal 20 24 --svg plan.svg)
cspace_app_test(grid.scene_without_cell --exit 2 --empty-stdout --stderr "cspace-grid: error: rasterising" --stderr "needs --cell SIZE"
  -- ${GRID} plan ${DATA}/env1.scene --start 1 1 --goal 2 2)
cspace_app_test(grid.bad_heuristic --exit 2 --empty-stdout --stderr "unknown name 'taxicab'" --stderr "Run with --help"
  -- ${GRID} plan ${MAI}/arena.map --start 1 11 --goal 20 24 --heuristic taxicab)
cspace_app_test(grid.bad_connectivity --exit 2 --empty-stdout
  -- ${GRID} plan ${MAI}/arena.map --start 1 11 --goal 20 24 --connectivity 6)

set(BUG $<TARGET_FILE:cspace-bug>)
cspace_app_test(bug.help --exit 0 --stdout "Usage" --stdout "--algorithm" -- ${BUG} --help)
cspace_app_test(bug.compare_help --exit 0 --stdout "side by side" -- ${BUG} compare --help)
cspace_app_test(bug.bug2_u --exit 0 --stdout "Bug 2: reached the goal" --stdout "length 22," --xml u.svg
  -- ${BUG} ${DATA}/bug-u.scene --algorithm bug2 --svg u.svg)
cspace_app_test(bug.bug1_u --exit 0 --stdout "length 54," --stdout "H1 (5, 4)  L1 (5, 2)"
  -- ${BUG} ${DATA}/bug-u.scene --algorithm bug1)
cspace_app_test(bug.compare_spiral --exit 0 --stdout "shorter: Bug 1" -- ${BUG} compare ${DATA}/bug-spiral.scene)
cspace_app_test(bug.compare_u --exit 0 --stdout "shorter: Bug 2" -- ${BUG} compare ${DATA}/bug-u.scene)
# Coordinates beyond 2^53 (a review found the outside box's margin of 1 lost in doubles there).
cspace_app_test(bug.huge_coordinates --exit 0 --stdout "Bug 2: no path: back at the hit point" --stdout "H1 (4, 2)"
  -- ${BUG} ${PROJECT_SOURCE_DIR}/tests/data/bug-1e16.scene --start 1 2 --goal 8 2)
# The scene's headings: translating apps refuse differing start and goal headings unless
# --theta picks one; the overlap analysis looks at both.
set(TURNING ${CMAKE_CURRENT_SOURCE_DIR}/../data/turning.scene)
cspace_app_test(visgraph.headings_differ --exit 1 --empty-stdout
  --stderr "the scene's start heading (0) and goal heading (90) differ"
  -- ${VISGRAPH} ${TURNING})
cspace_app_test(visgraph.headings_theta --exit 0 --stdout "C-space mode at 90 degrees" --stdout "length: 8"
  -- ${VISGRAPH} ${TURNING} --theta 90)
cspace_app_test(overlap.scene_headings --exit 0 --stdout "headings (degrees): 0 90" --stdout "L     R     disjoint"
  -- ${OVERLAP} ${TURNING})
# compare is a real subcommand: the main command's options go before or after it.
cspace_app_test(bug.json_before_compare --exit 0 --stdout "\"bug2\":" --stdout "\"status\": \"found\""
  -- ${BUG} --json compare ${DATA}/bug-u.scene)
cspace_app_test(bug.scene_before_compare --exit 0 --stdout "shorter: Bug 2" -- ${BUG} ${DATA}/bug-u.scene compare)
cspace_app_test(bug.compare_refuses_algorithm --exit 2 --empty-stdout --stderr "compare runs both algorithms"
  -- ${BUG} compare ${DATA}/bug-u.scene --algorithm bug1)
cspace_app_test(bug.compare_svg --exit 0 --xml both.svg --stdout "shorter:" -- ${BUG} compare ${DATA}/bug-u.scene --svg both.svg)
cspace_app_test(bug.scene_robot_noted --exit 0 --stderr "the scene's robot 'box' is not used"
  -- ${BUG} ${DATA}/narrow-gap.scene)
# Apps that take a robot use the scene's own (and its heading) unless told otherwise.
cspace_app_test(visgraph.scene_robot --exit 0 --stdout "robot: box (the scene's, C-space mode at 0 degrees)"
  -- ${VISGRAPH} ${DATA}/narrow-gap.scene)
cspace_app_test(visgraph.point_flag --exit 0 --stdout "robot: point" --stdout "length: 8"
  -- ${VISGRAPH} ${DATA}/narrow-gap.scene --point --start 4.15 1 --goal 4.15 9)
cspace_app_test(bug.ring --exit 0 --stdout "no path" -- ${BUG} ${CMAKE_CURRENT_SOURCE_DIR}/../data/ring.scene --algorithm bug1)
cspace_app_test(bug.json --exit 0 --stdout "\"status\": \"found\"" -- ${BUG} ${DATA}/env1.scene --json)
cspace_app_test(bug.start_inside --exit 1 --empty-stdout --absent out.svg --stderr "start (3.5, 4) is inside obstacle 'A'"
  -- ${BUG} ${DATA}/env1.scene --start 3.5 4 --svg out.svg)
cspace_app_test(bug.no_goal --exit 2 --empty-stdout --stderr "has no start or goal" -- ${BUG} ${DATA}/l-room.poly)
cspace_app_test(bug.bad_algorithm --exit 2 --empty-stdout -- ${BUG} ${DATA}/env1.scene --algorithm bug3)

# Awkward valid input (tests/data/hard/): re-encoded files give the clean files' answers; the
# far-and-fine world (coordinates near 1e9, features of 1e-6) gives the answers derived by hand
# in its comments; the million-vertex star is checked against awk computations.
set(HARD ${PROJECT_SOURCE_DIR}/tests/data/hard)
add_test(NAME app.hard_inputs
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-hard-inputs.sh ${HARD} ${DATA} ${MAI}
          $<TARGET_FILE_DIR:cspace-convert> ${WORK}/hard_inputs)
add_test(NAME app.hard_star_million
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-star.sh $<TARGET_FILE_DIR:cspace-convert> ${HARD}/star.awk
          ${WORK}/hard_star 1000000)
# About a minute: labelled slow, so `scripts/test --quick` (ctest -LE slow) skips it; CI runs it.
set_tests_properties(app.hard_star_million PROPERTIES TIMEOUT 1200 LABELS slow)
set(FINE ${HARD}/far-and-fine.scene)
# Point robot: straight up through the 1e-6 gap between A and B, 14e-6 long.
cspace_app_test(hard.fine_visgraph --exit 0 --stdout "length: 0.000014"
  --stdout "path: (1000000000.0000035, 1999999999.999995) (1000000000.0000035, 2000000000.000009)"
  -- ${VISGRAPH} ${FINE})
# A 1e-6 square robot: the gap is closed (C-obstacles of A and B share an edge), so around B:
# 2 sqrt(4² + 4.5²) + 5 = 17.0415945788 (units of 1e-6).
cspace_app_test(hard.fine_visgraph_robot --exit 0 --stdout "length: 0.000017041594578792297"
  --stdout "(1000000000.0000075, 1999999999.9999995) (1000000000.0000075, 2000000000.0000045)"
  -- ${VISGRAPH} ${FINE} --robot-rect 0.000001 0.000001)
cspace_app_test(hard.fine_overlap --exit 0
  --stdout "A     B     disjoint                      touching  closed passage (zero clearance)"
  --stdout "B     C     disjoint                      disjoint" --stdout "closed passages: 1"
  -- ${OVERLAP} ${FINE} --robot-rect 0.000001 0.000001)
cspace_app_test(hard.fine_bug --exit 0 --stdout "length 0.000014, D = 0.000014, 0 hits"
  -- ${BUG} ${FINE})
# 1e-6 cells: column 13 is the gap (free: the cells only touch A and B), column 11 is A's.
cspace_app_test(hard.fine_grid_gap --exit 0 --stdout "cost: 15" --stdout "length: 16 cells"
  -- ${GRID} plan ${FINE} --cell 0.000001 --start 13 25 --goal 13 10)
cspace_app_test(hard.fine_grid_around --exit 0 --stdout "cost: 16.65685424949238"
  -- ${GRID} plan ${FINE} --cell 0.000001 --start 11 25 --goal 11 10)
cspace_app_test(hard.fine_convert --exit 0 --stdout "rect B 1000000000.000004 2000000000 0.000003 0.000004"
  -- ${CONVERT} ${FINE} --to scene)

# Names with every XML escaping hazard and non-ASCII UTF-8: every app's SVG stays well-formed,
# and the names come back unchanged.
set(NAMES ${HARD}/names.scene)
cspace_app_test(names.convert --exit 0 --xml names.svg --stdout "rect 障害物 5 5 2 2" --stdout "rect 's' 5 1 1 1"
  -- ${CONVERT} ${NAMES} --svg names.svg --to scene)
cspace_app_test(names.overlap --exit 0 --xml names.svg --stdout "ロボット"
  -- ${OVERLAP} ${NAMES} --svg names.svg)
cspace_app_test(names.visgraph --exit 0 --xml names.svg --stdout "length:"
  -- ${VISGRAPH} ${NAMES} --robot ${NAMES} --svg names.svg --show-graph)
cspace_app_test(names.bug --exit 0 --xml names.svg --stdout "reached the goal"
  -- ${BUG} ${NAMES} --svg names.svg)
cspace_app_test(names.grid --exit 0 --xml names.svg --stdout "cost:"
  -- ${GRID} plan ${NAMES} --cell 0.5 --start 0 0 --goal 39 19 --svg names.svg)

# Every app's --json against its schema (docs/schemas/): a renamed or retyped field fails.
set(SCHEMAS ${PROJECT_SOURCE_DIR}/docs/schemas)
set(CHECK_JSON ${CMAKE_CURRENT_SOURCE_DIR}/check-json.py)
function(cspace_json_test name schema)
  add_test(NAME app.json_schema.${name} COMMAND ${CHECK_JSON} ${SCHEMAS}/${schema}.schema.json -- ${ARGN})
endfunction()
cspace_json_test(visgraph visgraph ${VISGRAPH} ${DATA}/env1.scene --json)
cspace_json_test(visgraph_robot visgraph ${VISGRAPH} ${DATA}/narrow-gap.scene --json)
cspace_json_test(visgraph_no_path visgraph ${VISGRAPH} ${CMAKE_CURRENT_SOURCE_DIR}/../data/ring.scene --json)
cspace_json_test(visgraph_graph visgraph ${VISGRAPH} ${DATA}/env1.scene --engine graph --json)
cspace_json_test(visgraph_queries visgraph ${VISGRAPH} ${DATA}/env1.scene --queries ${CMAKE_CURRENT_SOURCE_DIR}/../data/env1.queries --json)
cspace_json_test(visgraph_queries_graph visgraph ${VISGRAPH} ${DATA}/env1.scene --engine graph --queries ${CMAKE_CURRENT_SOURCE_DIR}/../data/env1.queries --json)
cspace_json_test(overlap cspace-overlap ${OVERLAP} ${DATA}/passages.scene --thetas 4 --json)
cspace_json_test(bug cspace-bug ${BUG} ${DATA}/bug-u.scene --json)
cspace_json_test(bug_no_path cspace-bug ${BUG} ${CMAKE_CURRENT_SOURCE_DIR}/../data/ring.scene --algorithm bug1 --json)
cspace_json_test(bug_compare cspace-bug-compare ${BUG} --json compare ${DATA}/bug-spiral.scene)
cspace_json_test(grid_plan cspace-grid-plan ${GRID} plan ${MAI}/arena.map --start 1 11 --goal 20 24 --json)
cspace_json_test(grid_audit cspace-grid-audit ${GRID} audit ${MAI}/arena.map --goal 24 24 --all --json)
cspace_json_test(grid_scen cspace-grid-scen ${GRID} scen ${MAI}/arena.map.scen --json)

# Every app on every bad input file.
# In three shares that ctest runs side by side.
foreach(k 1 2 3)
  add_test(NAME app.bad_inputs.${k}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-bad-inputs.sh ${BAD} $<TARGET_FILE_DIR:cspace-convert>
            ${PROJECT_SOURCE_DIR}/tests/data/movingai/arena.map ${WORK}/bad_inputs.${k} ${k}/3)
endforeach()

# Pictures explain themselves (titles, legends, every heading, the robot analysed) and render
# alike in a browser (headless Chromium) and in librsvg; the render check fails on a picture
# they draw differently.
find_program(CSPACE_RSVG rsvg-convert REQUIRED)
find_program(CSPACE_CHROMIUM chromium REQUIRED)
# Debian's python3 (with python3-pil), not another python3 earlier on PATH.
find_program(CSPACE_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME app.svg_pictures
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-svgs.sh $<TARGET_FILE_DIR:cspace-convert> ${DATA}
          ${PROJECT_SOURCE_DIR}/tests/data ${CSPACE_SYSTEM_PYTHON} ${WORK}/svg_pictures)
add_test(NAME app.svg_render_check_can_fail
  COMMAND ${CSPACE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check-render.py ${WORK}/render_can_fail
          ${PROJECT_SOURCE_DIR}/tests/data/render-differs.svg)
# A headless browser takes seconds a picture: labelled slow (CI runs them; --quick skips them).
set_tests_properties(app.svg_pictures app.svg_render_check_can_fail PROPERTIES LABELS slow)
set_tests_properties(app.svg_render_check_can_fail PROPERTIES
  PASS_REGULAR_EXPRESSION "FAIL [^\n]*render-differs.svg: 200 x 100, [0-9.]+% of pixels differ")

# One error format: FILE:LINE:COL for what a file says, APP: error: for the rest; every usage
# error exits 2 with the --help hint.
set(TDATA ${PROJECT_SOURCE_DIR}/tests/data)
cspace_app_test(errors.start_option_in_obstacle --exit 1 --empty-stdout
  --stderr "visgraph: error: --start (3.5, 5) is inside obstacle 'A'"
  -- ${VISGRAPH} ${DATA}/env1.scene --start 3.5 5)
cspace_app_test(errors.cannot_write --exit 1 --empty-stdout
  --stderr "visgraph: error: cannot write /nonexistent-dir/x.svg: No such file or directory"
  -- ${VISGRAPH} ${DATA}/env1.scene --svg /nonexistent-dir/x.svg)
cspace_app_test(errors.file_start_in_cobstacle --exit 1 --empty-stdout
  --stderr "cspace-start-blocked.scene:7:7: error: start (2.6, 5) is inside the C-obstacle of 'A'"
  -- ${VISGRAPH} ${TDATA}/cspace-start-blocked.scene)
cspace_app_test(errors.thetas_not_whole --exit 2 --empty-stdout
  --stderr "cspace-overlap: error: --thetas: 'four' is not a whole number" --stderr "Run with --help for more information."
  -- ${OVERLAP} ${DATA}/env1.scene --thetas four)
cspace_app_test(errors.theta_not_a_number --exit 2 --empty-stdout --stderr "visgraph: error: --theta: 'abc' is not a number"
  -- ${VISGRAPH} ${DATA}/env1.scene --theta abc)
cspace_app_test(errors.unknown_subcommand --exit 2 --empty-stdout
  --stderr "cspace-grid: error: unknown subcommand 'foo': the subcommands are plan, audit and scen"
  -- ${GRID} foo)
cspace_app_test(errors.no_subcommand --exit 2 --empty-stdout --stderr "a subcommand is required, before its options: plan, audit or scen"
  -- ${GRID})
cspace_app_test(errors.unknown_option --exit 2 --empty-stdout --stderr "cspace-bug: error: unknown option or extra argument: --frob"
  -- ${BUG} ${DATA}/env1.scene --frob)
cspace_app_test(errors.bad_method --exit 2 --empty-stdout --stderr "--method: 'fast' is not one of naive, sweep, reduced"
  -- ${VISGRAPH} ${DATA}/env1.scene --method fast)
cspace_app_test(errors.weight_below_one --exit 2 --empty-stdout --stderr "--weight: must be at least 1, got 0.5"
  -- ${GRID} plan ${MAI}/arena.map --start 1 1 --goal 2 2 --weight 0.5)
cspace_app_test(errors.cell_not_whole --exit 2 --empty-stdout --stderr "--start: 'a' is not a whole number"
  -- ${GRID} plan ${MAI}/arena.map --start 1 a --goal 2 2)
cspace_app_test(errors.grid_blocked_start --exit 1 --empty-stdout --stderr "cspace-grid: error: --start (0, 0) is blocked"
  -- ${GRID} plan ${MAI}/arena.map --start 0 0 --goal 20 24)
cspace_app_test(errors.no_start_is_usage --exit 2 --empty-stdout
  --stderr "visgraph: error: ${DATA}/l-room.poly has no start or goal" --stderr "Run with --help"
  -- ${VISGRAPH} ${DATA}/l-room.poly)
cspace_app_test(errors.unknown_output_format --exit 2 --empty-stdout --absent x.png
  --stderr "cspace-convert: error: cannot tell the output format of 'x.png' from its extension"
  -- ${CONVERT} ${DATA}/env1.scene -o x.png)
cspace_app_test(errors.headings_differ_at_goal_line --exit 1 --empty-stdout
  --stderr "turning.scene:" --stderr ": error: the scene's start heading (0) and goal heading (90) differ"
  -- ${VISGRAPH} ${TURNING})

# Settings are visible: defaults in --help, the search's settings and path, the audit's columns,
# what WKT drops.
cspace_app_test(settings.help_defaults --exit 0 --stdout "{naive,sweep,reduced}=sweep" --stdout "=astar"
  -- ${VISGRAPH} --help)
cspace_app_test(settings.grid_help_defaults --exit 0 --stdout "=octile" --stdout "=1.5" -- ${GRID} plan --help)
cspace_app_test(settings.grid_plan --exit 0
  --stdout "settings: 4-connected, uniform costs, corner cutting off, wastar with heuristic manhattan, weight 2"
  --stdout "start (1, 11), goal (20, 24)" --stdout "path: (1, 11) "
  -- ${GRID} plan ${MAI}/arena.map --start 1 11 --goal 20 24 --connectivity 4 --cost uniform --search wastar
     --heuristic manhattan --weight 2)
cspace_app_test(settings.audit_columns --exit 0 --stdout "columns: k = connectivity"
  --stdout "con = consistent" -- ${GRID} audit ${MAI}/arena.map --goal 24 24)
cspace_app_test(settings.wkt_drops --exit 0 --stdout "POLYGON"
  --stderr "cspace-convert: note: WKT cannot hold the bounds, the start, the goal and the obstacle names"
  -- ${CONVERT} ${DATA}/env1.scene --to wkt)
# .scene holds everything: no note on stderr.
cspace_app_test(settings.scene_drops_nothing --exit 0 --stdout "rect A 3 3 1 4" --empty-stderr -- ${CONVERT} ${DATA}/env1.scene)

# Exact numbers print exactly: the hit point on x = 3 is (3, 0.48125), not an ulp off; lengths
# are the nearest doubles of the exact sums (Python's decimal at 60 digits: 2√13 + 2√5 for env1).
cspace_app_test(exact.hit_point --exit 0 --stdout "H1 (3, 0.48125)  L1 (4, 0.54375)" --stdout "D = 9.61873172512884,"
  -- ${BUG} ${TDATA}/hit-on-x3.scene)
cspace_app_test(exact.times_in_ms --exit 0 --stdout " ms (visibility " -- ${VISGRAPH} ${DATA}/env1.scene --engine graph)
cspace_app_test(exact.times_in_ms_mesh --exit 0 --stdout " ms (triangulation " -- ${VISGRAPH} ${DATA}/env1.scene)

# Smaller: the .scen's map not beside it, plurals, compare's --svg before the subcommand, a
# failure reason said once.
cspace_app_test(scen.map_not_beside --exit 2 --empty-stdout
  --stderr "the scenarios' map 'maps/dao/arena.map' is not beside" --stderr "give --map FILE"
  -- ${GRID} scen ${WORK}/scen.map_not_beside/arena.map.scen)
file(MAKE_DIRECTORY ${WORK}/scen.map_not_beside)
file(COPY ${MAI}/arena.map.scen DESTINATION ${WORK}/scen.map_not_beside)
cspace_app_test(plurals.one_hit --exit 0 --stdout "1 hit, 1 leave" -- ${BUG} ${DATA}/bug-u.scene)
cspace_app_test(plurals.one_pair --exit 0 --stdout "(2 obstacles, 1 pair)" --stdout "1 candidate pair;"
  -- ${OVERLAP} ${DATA}/env1.scene --robot-rect 2 2)
cspace_app_test(bug.svg_before_compare --exit 0 --xml both.svg --stdout "shorter:"
  -- ${BUG} --svg both.svg compare ${DATA}/bug-u.scene)
cspace_app_test(bug.reason_once --exit 0 --stdout "Bug 1: no path: the goal direction is blocked"
  -- ${BUG} ${TDATA}/ring.scene --algorithm bug1)
# The audit's worst cell: h and h* as the doubles nearest 11 + 3√2 and 7 + 19√2 (Python's decimal
# at 60 digits), equal where the heuristic is exact (the running sums differ in the last place).
cspace_app_test(exact.audit_values --exit 0 --stdout "(21, 10) h=15.242640687119286 h*=15.242640687119286"
  --stdout "(46, 1) h=45 h*=33.8700576850888" -- ${GRID} audit ${MAI}/arena.map --goal 24 24 --all)

# Every `$ app …` example in docs/*.md prints what the doc shows (times masked).
add_test(NAME docs.examples
  COMMAND ${CSPACE_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/docs-examples --check $<TARGET_FILE_DIR:visgraph>)

# Review findings (issue 12): each a case that failed before its fix.
# A file name that is not UTF-8 (byte 0xFF) in --json: replaced by U+FFFD, not a crash.
add_test(NAME app.review.json_non_utf8_name
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-odd-name.sh $<TARGET_FILE_DIR:visgraph> ${DATA} ${WORK}/json_name)
add_test(NAME app.review.stdout_full
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-app.sh --exit 1 --stderr "visgraph: error: cannot write standard output"
          -- sh -c "$<TARGET_FILE:visgraph> ${DATA}/env1.scene > /dev/full")
# 3 / 0.9 = 10/3, nearest double 3.3333333333333335 (3 / the double 0.9 gives 3.333333333333333).
cspace_app_test(review.heuristic_decimal_divisor --exit 0 --stdout "(0, 0) h=3.3333333333333335 h*=3"
  -- ${GRID} audit ${TDATA}/row4.txt --goal 3 0 --heuristic manhattan/0.9 --cost uniform --connectivity 4)
cspace_app_test(review.wkt_shortest --exit 0 --exists c.wkt
  -- ${OVERLAP} ${DATA}/env1.scene --robot ${DATA}/robots/box.scene --theta 30 --wkt c.wkt)
cspace_app_test(review.start_option_replaces_blocked_file_start --exit 0 --stdout "length:"
  -- ${VISGRAPH} ${TDATA}/blocked-start.scene --start 1 1)
cspace_app_test(review.bug_start_option_replaces_blocked_file_start --exit 0 --stdout "reached the goal"
  -- ${BUG} ${TDATA}/blocked-start.scene --start 1 1)
cspace_app_test(review.blocked_file_start_without_option --exit 1 --stderr "blocked-start.scene:6:7: error: start (3.5, 5) is inside obstacle 'A'"
  -- ${VISGRAPH} ${TDATA}/blocked-start.scene)
cspace_app_test(review.options_before_subcommand --exit 2 --stderr "a subcommand is required, before its options: plan, audit or scen"
  -- ${GRID} --start 0 0)
cspace_app_test(review.option_twice --exit 2 --stderr "--theta: given more than once" -- ${VISGRAPH} ${DATA}/env1.scene --theta 3 --theta 4)
cspace_app_test(review.option_without_value --exit 2 --stderr "--svg: needs a value" -- ${VISGRAPH} ${DATA}/env1.scene --svg)
cspace_app_test(review.empty_file_name --exit 2 --empty-stdout --stderr "cspace-convert: error: --output: needs a value" -- ${CONVERT} ${DATA}/env1.scene -o "")
cspace_app_test(review.empty_svg_name --exit 2 --empty-stdout --stderr "--svg: needs a value" -- ${CONVERT} ${DATA}/env1.scene --svg=)
cspace_app_test(review.empty_input_name --exit 2 --empty-stdout --stderr "IN: an empty file name" -- sh -c "${CONVERT} ''")
cspace_app_test(review.compare_neither --exit 0 --stdout "shorter: neither reached the goal" -- ${BUG} compare ${TDATA}/ring.scene)
cspace_app_test(review.scen_two_maps --exit 2 --stderr "the scenarios name more than one map" -- ${GRID} scen ${MAI}/two-maps.scen)
cspace_app_test(review.help_shows_point_options --exit 0 --stdout "--start X Y" -- ${VISGRAPH} --help)
cspace_app_test(review.minus_zero --exit 0 --stdout "headings (degrees): 0" -- ${OVERLAP} ${DATA}/env1.scene --theta -0)
cspace_app_test(review.whole_number_space --exit 2 --stderr "' 4' is not a whole number" -- ${OVERLAP} ${DATA}/env1.scene --thetas " 4")
# What the checks above cannot see in stdout: the WKT's numbers, and help without "=[]".
add_test(NAME app.review.wkt_digits
  COMMAND sh -c "grep -q '2.441987298107769 ' ${WORK}/review.wkt_shortest/c.wkt && ! grep -q '2.4419872981077688' ${WORK}/review.wkt_shortest/c.wkt")
set_tests_properties(app.review.wkt_digits PROPERTIES DEPENDS app.review.wkt_shortest)
add_test(NAME app.review.help_defaults_clean
  COMMAND sh -c "! $<TARGET_FILE:visgraph> --help | grep -F '=[]' && ! $<TARGET_FILE:cspace-overlap> --help | grep -F 'thetas INT:in [1 - 3600]=0'")

# cspace-check: FCL verdicts, clearance, many poses, slices.
set(CHECKAPP $<TARGET_FILE:cspace-check>)
cspace_app_test(check.help --exit 0 --stdout "Usage" --stdout "--slice" -- ${CHECKAPP} --help)
cspace_app_test(check.free --exit 0 --stdout "free" --stdout "clearance: 0.5 (nearest: bounds)"
  -- ${CHECKAPP} ${DATA}/env1.scene --robot-rect 1 0.5)
cspace_app_test(check.colliding_json --exit 0 --stdout "\"colliding\": true" --stdout "\"hit\": \"A\"" --stdout "\"clearance\": 0.0"
  -- ${CHECKAPP} ${DATA}/env1.scene --robot-rect 1 0.5 --pose 3.2 5 0 --json)
cspace_app_test(check.turned --exit 0 --stdout "at 30 degrees" --stdout "free" --xml robot.svg
  -- ${CHECKAPP} ${DATA}/env1.scene --robot ${DATA}/robots/box.scene --pose 5 5 30 --svg robot.svg)
cspace_app_test(check.slice --exit 0 --xml slice.svg
  -- ${CHECKAPP} ${DATA}/env1.scene --robot ${DATA}/robots/box.scene --pose 5 5 30 --svg slice.svg --slice --slice-cells 40)
cspace_app_test(check.poses --exit 0 --stdout "free\ncolliding A\ncolliding bounds" --stderr "3 poses in"
  -- ${CHECKAPP} ${DATA}/env1.scene --robot-rect 1 0.5 --poses ${TDATA}/env1-poses.txt)
cspace_app_test(check.bad_poses --exit 1 --empty-stdout --stderr "poses-not-a-number.txt:1:3: error: 'x' is not a number"
  -- ${CHECKAPP} ${DATA}/env1.scene --robot-rect 1 0.5 --poses ${TDATA}/poses-not-a-number.txt)
cspace_app_test(check.needs_robot --exit 2 --empty-stdout --stderr "cspace-check needs a robot with an outline"
  -- ${CHECKAPP} ${DATA}/env1.scene)
# Chains: the scene's (chain-horn-10 at its start), one from the options, and every bad value.
cspace_app_test(check.chain_scene --exit 0 --stdout "chain horn10 (the scene's, 10 links" --stdout "joints: 0 18 18" --stdout "free"
  -- ${CHECKAPP} ${DATA}/chain-horn-10.scene)
cspace_app_test(check.chain_options_json --exit 0 --stdout "\"colliding\": true" --stdout "\"hit\": \"B\"" --stdout "\"kind\": \"chain\""
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --link-length 1 --link-width 0.1 --base 4.5 5.5 0 --joints 0 0 0 --json)
cspace_app_test(check.chain_svg --exit 0 --stdout "colliding links 1 and 3" --xml chain.svg
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --link-length 1 --base 1 8 0 --joints 0 170 170 --svg chain.svg)
cspace_app_test(check.chain_beyond_bounds --exit 0 --stdout "colliding bounds"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 2 --base 20 20 0)
cspace_app_test(check.chain_poses --exit 0 --stdout "free\ncolliding lower" --stderr "2 poses in"
  -- ${CHECKAPP} ${DATA}/chain-horn-10.scene --poses ${TDATA}/horn-10-joints.txt)
cspace_app_test(check.chain_zero_links --exit 1 --empty-stdout --stderr "--chain: a chain needs a whole number of links from 1 to 100000, got '0'"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 0)
cspace_app_test(check.chain_negative_width --exit 1 --empty-stdout --stderr "--link-width: a link's width must not be negative, got -0.5"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --link-width -0.5)
cspace_app_test(check.chain_nan_width --exit 1 --empty-stdout --stderr "--link-width: 'nan' is not a finite number"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --link-width nan)
cspace_app_test(check.chain_infinite_angle --exit 1 --empty-stdout --stderr "--joints: 'inf' is not a finite number"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 2 --joints 10 inf)
cspace_app_test(check.chain_joint_count --exit 1 --empty-stdout --stderr "--joints: the chain has 3 links but 2 angles were given"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --joints 10 20)
cspace_app_test(check.chain_nan_base --exit 1 --empty-stdout --stderr "--base: 'nan' is not a finite number"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --base 1 nan 0)
cspace_app_test(check.chain_bad_poses --exit 1 --empty-stdout --stderr "horn-10-bad-joints.txt:2:1: error: a pose is 10 joint angles in degrees (one per link), got 3 values"
  -- ${CHECKAPP} ${DATA}/chain-horn-10.scene --poses ${TDATA}/horn-10-bad-joints.txt)
cspace_app_test(check.chain_not_a_count --exit 1 --empty-stdout --stderr "--chain: a chain needs a whole number of links from 1 to 100000, got '+3'"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain +3)
cspace_app_test(check.poses_and_svg --exit 2 --empty-stdout --stderr "--poses checks every pose of a file"
  -- ${CHECKAPP} ${DATA}/chain-horn-10.scene --poses ${TDATA}/horn-10-joints.txt --svg never.svg)
cspace_app_test(check.chain_and_rect --exit 2 --empty-stdout --stderr "--chain and --robot/--robot-rect name two robots"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --robot-rect 1 1)
cspace_app_test(check.joints_without_chain --exit 2 --empty-stdout --stderr "are for a chain: give --chain N"
  -- ${CHECKAPP} ${DATA}/env2.scene --robot-rect 1 1 --joints 1 2)
cspace_app_test(check.chain_pose --exit 2 --empty-stdout --stderr "--pose places a rigid robot"
  -- ${CHECKAPP} ${DATA}/env2.scene --chain 3 --pose 1 1 0)
cspace_app_test(check.slice_needs_svg --exit 2 --empty-stdout --stderr "--slice draws a picture"
  -- ${CHECKAPP} ${DATA}/env1.scene --robot-rect 1 1 --slice)

# cspace-plan: planners by name, seeds, JSON, pictures, errors.
set(PLANAPP $<TARGET_FILE:cspace-plan>)
cspace_app_test(plan.help --exit 0 --stdout "Usage" --stdout "--planner" --stdout "--animate" -- ${PLANAPP} --help)
cspace_app_test(plan.list --exit 0 --stdout "RRTConnect\n" --stdout "RTP\n" --stdout "KPIECE1\n" -- ${PLANAPP} --list-planners)
cspace_app_test(plan.point_json --exit 0 --stdout "\"status\": \"exact\"" --stdout "\"optimality_ratio\"" --stdout "\"certified\": true"
  -- ${PLANAPP} ${DATA}/env2.scene --point --start 1 1 --goal 9 9 --seed 1 --json)
cspace_app_test(plan.box_svg --exit 0 --stdout "status: exact" --stdout "certified re-check: every motion free" --xml box.svg
  -- ${PLANAPP} ${DATA}/env1.scene --robot-rect 1 0.5 --start 1 1 0 --goal 9 9 0 --seed 2 --simplify --svg box.svg --show-graph --animate)
cspace_app_test(plan.rtp_chain --exit 0 --stdout "status: exact" --stdout "chain horn10 (10 links)" --xml chain.svg
  -- ${PLANAPP} ${DATA}/chain-horn-10.scene --planner RTP --time 300 --seed 5 --svg chain.svg --animate)
cspace_app_test(plan.unknown_planner --exit 1 --empty-stdout --stderr "unknown planner 'RRRT'" --stderr "known planners: ABITstar, AITstar"
  -- ${PLANAPP} ${DATA}/env1.scene --point --start 1 1 --goal 9 9 --planner RRRT)
cspace_app_test(plan.start_collides --exit 1 --empty-stdout --stderr "the start (3.5, 4) collides with A"
  -- ${PLANAPP} ${DATA}/env1.scene --point --start 3.5 4 --goal 9 9)
cspace_app_test(plan.goal_collides_box --exit 1 --empty-stdout --stderr "the goal (9.8, 9, 0 degrees) collides with bounds"
  -- ${PLANAPP} ${DATA}/env1.scene --robot-rect 1 0.5 --start 1 1 0 --goal 9.8 9 0)
cspace_app_test(plan.bad_state --exit 1 --empty-stdout --stderr "--start: this problem's states are X Y THETA (degrees), got 2 values"
  -- ${PLANAPP} ${DATA}/env1.scene --robot-rect 1 0.5 --start 1 1 --goal 9 9 0)
cspace_app_test(plan.bad_param --exit 1 --empty-stdout --stderr "planner RTP has no parameter 'speed'"
  -- ${PLANAPP} ${DATA}/env1.scene --point --start 1 1 --goal 9 9 --planner RTP --param speed=2)
cspace_app_test(plan.heading_180 --exit 0 --stdout "status: exact"
  -- ${PLANAPP} ${DATA}/env2.scene --robot-rect 1 0.5 --start 1 1 180 --goal 9 9 -180 --planner RRT --seed 1)
cspace_app_test(plan.discrete_through_thin_wall --exit 0 --stdout "status: none" --stdout "failed the certified re-check"
  -- ${PLANAPP} ${TDATA}/thin-wall.scene --point --start 1 5 --goal 9 5 --motion discrete --seed 1)
cspace_app_test(plan.huge_time --exit 1 --empty-stdout --stderr "the planning time must be a number of seconds in (0, 1e6"
  -- ${PLANAPP} ${DATA}/env1.scene --point --start 1 1 --goal 9 9 --time 1e10)
cspace_app_test(plan.nan_param --exit 1 --empty-stdout --stderr "planner RTP: bad value 'nan' for parameter 'goal_bias'"
  -- ${PLANAPP} ${DATA}/env1.scene --point --start 1 1 --goal 9 9 --planner RTP --param goal_bias=nan)
cspace_app_test(plan.outside_bounds --exit 1 --empty-stdout --stderr "the start (-1, 1) lies outside the planning bounds"
  -- ${PLANAPP} ${DATA}/env1.scene --point --start -1 1 --goal 9 9)
add_test(NAME app.plan.seed_reproduces
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-plan-seed.sh ${PLANAPP} ${DATA}/env2.scene --robot-rect 1 0.5 --start 1 1 0 --goal 9 9 0 --planner RRT)

# cspace-bench: OMPL's log read by ompl_benchmark_statistics, the page in a browser, shards and
# their merge, the built-in scenes, and every bad input refused before a run starts.
set(BENCHAPP $<TARGET_FILE:cspace-bench>)
foreach(check database browser shards)
  add_test(NAME app.bench.${check}
    COMMAND ${CSPACE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check-bench.py ${check} ${BENCHAPP} ${WORK}/bench_${check})
endforeach()
add_test(NAME app.bench.scenes
  COMMAND ${CSPACE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check-bench.py scenes ${BENCHAPP} ${WORK}/bench_scenes ${DATA})
set_tests_properties(app.bench.browser PROPERTIES LABELS slow)
cspace_app_test(bench.help --exit 0 --stdout "Usage" --stdout "chain" --stdout "merge" -- ${BENCHAPP} --help)
cspace_app_test(bench.chain_help --exit 0 --stdout "--links" --stdout "--shard" --stdout "--planners" -- ${BENCHAPP} chain --help)
cspace_app_test(bench.no_subcommand --exit 2 --empty-stdout --stderr "a subcommand is required" -- ${BENCHAPP})
cspace_app_test(bench.unknown_planner --exit 1 --empty-stdout --absent out --stderr "unknown planner 'RRRT'" --stderr "known planners: ABITstar"
  -- ${BENCHAPP} point env1 --planners RRT,RRRT -o out)
cspace_app_test(bench.zero_runs --exit 1 --empty-stdout --absent out --stderr "--runs: 0 is not in [1, 1000000]"
  -- ${BENCHAPP} chain --runs 0 -o out)
cspace_app_test(bench.zero_time --exit 1 --empty-stdout --absent out --stderr "--time: must be positive, got 0"
  -- ${BENCHAPP} box env2 --time 0 -o out)
cspace_app_test(bench.negative_time --exit 1 --empty-stdout --absent out --stderr "--time: must be positive, got -1"
  -- ${BENCHAPP} box env2 --time -1 -o out)
cspace_app_test(bench.nan_time --exit 1 --empty-stdout --absent out --stderr "--time: 'nan' is not a number"
  -- ${BENCHAPP} box env2 --time nan -o out)
cspace_app_test(bench.shard_3_of_2 --exit 1 --empty-stdout --absent out --stderr "shard 3/2 does not exist: K/M needs 1 <= K <= M"
  -- ${BENCHAPP} point env1 --shard 3/2 -o out)
cspace_app_test(bench.shard_0 --exit 1 --empty-stdout --absent out --stderr "shard 0/2 does not exist"
  -- ${BENCHAPP} point env1 --shard 0/2 -o out)
cspace_app_test(bench.shard_text --exit 1 --empty-stdout --absent out --stderr "--shard: '2' is not K/M"
  -- ${BENCHAPP} point env1 --shard 2 -o out)
cspace_app_test(bench.twice --exit 1 --empty-stdout --absent out --stderr "planner RRT is named twice"
  -- ${BENCHAPP} point env1 --planners RRT,RRT -o out)
cspace_app_test(bench.seed_overflow --exit 1 --empty-stdout --absent out --stderr "seeds 4294967290 to 4294967309 go beyond 4294967295"
  -- ${BENCHAPP} chain --seed 4294967290 -o out)
cspace_app_test(bench.links_1 --exit 1 --empty-stdout --absent out --stderr "--links: 1 is not in [2, 1000]"
  -- ${BENCHAPP} chain --links 1 -o out)
cspace_app_test(bench.missing_scene --exit 1 --empty-stdout --absent out --stderr "nope.scene:1:1: error: cannot open file"
  -- ${BENCHAPP} box nope.scene -o out)
cspace_app_test(bench.merge_not_output --exit 1 --empty-stdout --absent out --stderr "not a cspace-bench output directory"
  -- ${BENCHAPP} merge ${DATA} -o out)
cspace_app_test(bench.box_env2 --exit 0 --stdout "env2-box: 4 runs" --exists out/index.html --exists out/benchmark.log
  --exists out/runs.csv --xml out/time.svg --xml out/length.svg --xml out/states.svg --xml out/solved.svg
  -- ${BENCHAPP} box env2 --planners RRTConnect,RTP --runs 2 --time 5 --simplify -o out)
cspace_app_test(bench.chain_4 --exit 0 --stdout "chain-horn-4: 2 runs" --exists out/paths/KPIECE1-0000.txt
  --stderr "KPIECE1 run 1 of 2"
  -- ${BENCHAPP} chain --links 4 --planners KPIECE1 --runs 2 --time 10 --motion discrete -o out)
cspace_app_test(bench.huge_memory --exit 1 --empty-stdout --absent out --stderr "the memory per run must be a number of MB in (0, 1e9"
  -- ${BENCHAPP} box env2 --memory 1e14 -o out)
cspace_app_test(bench.output_is_a_file --exit 1 --empty-stdout --stderr "cannot write ${DATA}/env1.scene/sub: ${DATA}/env1.scene is not a directory"
  -- ${BENCHAPP} point env1 --runs 1 --time 1 -o ${DATA}/env1.scene/sub)
cspace_app_test(bench.start_goal_options --exit 0 --stdout "env1-point: 2 runs" --exists out/runs.csv
  -- ${BENCHAPP} point ${DATA}/env1.scene --start 1 1 --goal 9 4 --planners RRTConnect --runs 2 --time 2 -q -o out)
