//! EHL mesh damping D_n, tractions, C_mesh and zeta(t) over the mesh cycle
//! (LK2011 eqs. 6-14, MODEL.md secs. 2-3). (issue 5; being written)
