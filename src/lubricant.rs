//! Lubricant model: two-slope viscosity (LK2011 eq. 5), Dowson-Higginson
//! density, Eyring effective viscosity, the ATF table (MODEL.md secs. 2, 7).
//! (issue 4; being written)
