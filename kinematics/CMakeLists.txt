# kinematics: UR-type and OPW arms, analytic IK and the surface-constrained Jacobian. Depends on Eigen (and TBB for the branch count).
add_library(surfcap_kinematics
  robot_model.cc
  joint_chain.cc
  opw_kinematics.cc
  opw_detection.cc
  numerical_inverse_kinematics.cc
  forward_kinematics.cc
  inverse_kinematics.cc
  tool_pose.cc
  constrained_jacobian.cc
  smallest_singular_value.cc
  capability.cc
  surface_point_kinematics.cc
  ellipse_verification.cc
  branch_choice.cc
  part_placement.cc
  workspace_reach.cc
  placement_objective.cc
  placement_search.cc
  placement_grid.cc
  path_feed.cc
  best_tool_roll.cc
)
target_include_directories(surfcap_kinematics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(surfcap_kinematics PUBLIC Eigen3::Eigen TBB::tbb PRIVATE NLopt::nlopt)
