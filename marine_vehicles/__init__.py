"""Vehicle homes: per vehicle its description (YAML table), model and plant core (no rclpy)."""
