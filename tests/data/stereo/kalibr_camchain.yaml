# A Kalibr camchain of the EuRoC VI-sensor pair (the values of the EuRoC
# sensor.yaml files; T_cn_cnm1 = T_BS(cam1)^-1 T_BS(cam0)).
cam0:
  cam_overlaps: [1]
  camera_model: pinhole
  distortion_coeffs: [-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05]
  distortion_model: radtan
  intrinsics: [458.654, 457.296, 367.215, 248.375]
  resolution: [752, 480]
  rostopic: /cam0/image_raw
cam1:
  T_cn_cnm1:
    - [0.999997256478, 0.00231206719242, 0.000376008102416, -0.110073808127]
    - [-0.00231713572328, 0.999898048507, 0.0140898358466, 0.000399121547014]
    - [-0.000343393120524, -0.0140906684527, 0.999900662638, -0.000853702503358]
    - [0, 0, 0, 1]
  cam_overlaps: [0]
  camera_model: pinhole
  distortion_coeffs: [-0.28368365, 0.07451284, -0.00010473, -3.55590700e-05]
  distortion_model: radtan
  intrinsics: [457.587, 456.134, 379.999, 255.238]
  resolution: [752, 480]
  rostopic: /cam1/image_raw
