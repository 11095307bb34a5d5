//! Control library (planner, tracker, laws).
