"""The closed loop: radar, upper controller, lower controller and plant over a batch."""
