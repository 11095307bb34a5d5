//! quick-xml writer for [`crate::ModelDescription`].
