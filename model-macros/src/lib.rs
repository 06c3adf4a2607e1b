//! The `model!` proc macro of liftchain: it will parse a chain description with syn, check
//! it, call `liftchain-derive` for the equations and emit them with quote. Nothing is
//! exported yet; the crate holds the place of the macro in the workspace.
