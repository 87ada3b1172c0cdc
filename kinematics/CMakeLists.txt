# kinematics: robot arms, the paper's surface-constrained method (Phase B) and the decisions built on
# it. Knows nothing of files, nor of geometry/: a surface point comes in as its position, normal and
# S matrices (method/surface_point_kinematics.h).
# Layers, bottom to top (each folder a library that links only the layers below it that it uses):
#   chain/      serial chains of joints, OPW kinematics and its detection, numerical IK
#   arms/       the robot model (built-in arms, UR DH, OPW, chains), FK, IK, workspace reach   uses chain
#   method/     the paper: tool pose, strong Jacobians, J_C#, capability, eq. 68 check         uses arms
#   placement/  where to put the part: objective, search (NLopt), grid                         uses method
#   planning/   branch choice, tool roll, path feed, time-optimal timing                       uses method
surfcap_layer(surfcap_kinematics_chain kinematics/chain
  SOURCES chain/joint_chain.cc chain/opw_kinematics.cc chain/opw_detection.cc chain/numerical_inverse_kinematics.cc
  PUBLIC_LIBS Eigen3::Eigen)
surfcap_layer(surfcap_kinematics_arms kinematics/arms
  SOURCES arms/robot_model.cc arms/forward_kinematics.cc arms/inverse_kinematics.cc arms/workspace_reach.cc
  USES surfcap_kinematics_chain)
surfcap_layer(surfcap_kinematics_method kinematics/method
  SOURCES method/tool_pose.cc method/constrained_jacobian.cc method/smallest_singular_value.cc method/capability.cc
    method/surface_point_kinematics.cc method/ellipse_verification.cc
  USES surfcap_kinematics_arms)
surfcap_layer(surfcap_kinematics_placement kinematics/placement
  SOURCES placement/part_placement.cc placement/placement_objective.cc placement/placement_search.cc
    placement/placement_grid.cc
  USES surfcap_kinematics_method
  PRIVATE_LIBS NLopt::nlopt TBB::tbb)
surfcap_layer(surfcap_kinematics_planning kinematics/planning
  SOURCES planning/branch_choice.cc planning/best_tool_roll.cc planning/path_feed.cc planning/time_optimal_path.cc
    planning/joint_move.cc planning/timed_path.cc
  USES surfcap_kinematics_method
  PRIVATE_LIBS TBB::tbb)

# The whole of kinematics/ for its users (pipeline/).
add_library(surfcap_kinematics INTERFACE)
target_link_libraries(surfcap_kinematics INTERFACE surfcap_kinematics_chain surfcap_kinematics_arms
  surfcap_kinematics_method surfcap_kinematics_placement surfcap_kinematics_planning)
