name: ros2-links
region: [[0, 0], [4, 0], [4, 4], [0, 4]]
interest: [{mean: [2, 2], sigma2: 1.0}]
robots:
  - {id: 1, start: [1, 1], heading_rad: 0.5}
  - {id: 2, start: [3, 3]}
hardware:
  model: unicycle
  ros2:
    domain_id: 7
    qos: sensor_data
    pose_timeout_s: 0.25
    robots:
      - {id: 1, namespace: /tb3_1, frame: {x_m: 0.95, y_m: 1.0, yaw_rad: 0.5}}
      - {id: 2, namespace: /lab/cf2, pose_source: pose_stamped, pose_topic: mocap/pose, command_sink: twist_stamped, command_topic: cmd}
