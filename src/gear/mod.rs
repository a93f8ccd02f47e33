//! Involute geometry, kinematics along the line of action, tooth-pair
//! stiffness and the quasi-static load distribution (MODEL.md secs. 4-5).
//! (issue 3; being written)
