"""Plant simulators (cores without rclpy) and their ROS 2 nodes."""
