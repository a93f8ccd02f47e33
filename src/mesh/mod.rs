//! The mesh layer: the EHL damping of each tooth pass (`damping`), the
//! asperity contact of rough flanks (`mixed`) and the one initialization
//! pipeline (`pipeline`: geometry, load table, EHL fill).
//!
//! Layer 3: builds on `model`, `numerics`, `gear`, `lubricant` and `ehl`.

pub mod damping;
pub mod gear_friction;
pub mod mixed;
pub mod operating_map;
pub mod pipeline;
