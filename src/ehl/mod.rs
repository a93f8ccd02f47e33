//! Line-contact EHL solver, steady and transient (MODEL.md sec. 6).
//! (issue 4; being written)
