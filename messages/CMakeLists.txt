# The messages shared by navbox-rt and the companion daemons, and the DDS
# plumbing both sides use.
#
#   navbox_msgs     : C types + topic descriptors generated from msg/*.idl by
#                     idlc. Depends only on CycloneDDS::ddsc.
#   navbox_messages : topics, QoS, participant, loopback config, conversions
#                     between the messages and the measurement vocabulary of
#                     rt_core/estimation, sample validation.
enable_language(C)  # idlc generates C (C99 compound literals)
include(NavboxIdl)

navbox_idl_library(navbox_msgs FILES
  msg/StateEstimate.idl
  msg/TriggerEvent.idl
  msg/DeltaPose.idl
  msg/PrfObservation.idl
  msg/Health.idl
  msg/SimCameraPose.idl
  msg/StereoImage.idl)
navbox_target_defaults(navbox_msgs)

add_library(navbox_messages STATIC
  dds_participant.cpp
  link_qos.cpp
  loopback_config.cpp
  stereo_qos.cpp
  msg_conversions.cpp
  sample_validation.cpp)
target_link_libraries(navbox_messages PUBLIC navbox_msgs navbox_rt_core navbox_hal CycloneDDS::ddsc)
navbox_target_defaults(navbox_messages)
