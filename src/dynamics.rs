//! The two-DOF torsional equations of motion with backlash (LK2011 eqs. 1,
//! 2, 10, 11; MODEL.md secs. 1, 3). (issue 2; being written)
