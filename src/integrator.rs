//! The time stepper used inside fmi2DoStep. (issue 2; being written)
