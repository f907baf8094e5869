cmake_minimum_required(VERSION 3.0.2)
project(explore_msgs)

find_package(catkin REQUIRED COMPONENTS geometry_msgs message_generation nav_msgs std_msgs)

add_message_files(FILES
  ExplorationStatus.msg
  Frontier.msg
  FrontierGain.msg
  FrontierProperties.msg
  LockstepDone.msg
  LockstepStep.msg
  Room.msg
)
add_service_files(FILES
  GetGroundTruth.srv
  GetNextGoal.srv
  MeasureMapAlignment.srv
  PredictLayout.srv
)
generate_messages(DEPENDENCIES geometry_msgs nav_msgs std_msgs)

catkin_package(CATKIN_DEPENDS geometry_msgs message_runtime nav_msgs std_msgs)
