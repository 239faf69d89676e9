"""Vehicle homes: each vehicle's description table, model and plant core (no rclpy here)."""
