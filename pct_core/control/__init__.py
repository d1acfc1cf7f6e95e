"""Control: units and their output functions, the hierarchy that wires them, the actuator, the agent."""
