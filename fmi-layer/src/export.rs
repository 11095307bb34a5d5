//! [`crate::export_fmi2!`] and [`crate::export_fmi3!`]: the exported C
//! symbols of FMI 2.0 and FMI 3.0, defined in the crate that builds the
//! shared library and bound there to its FMUs.
//!
//! The layer's functions in [`crate::abi`] carry the standard's names and C
//! signatures but are not exported themselves (a library linking the layer
//! could not otherwise choose its models). The macros define, in the module
//! they are invoked in, one `#[no_mangle] extern "C"` function per row of
//! the surface table ([`crate::surface`]) of their standard, each forwarding
//! to its namesake in [`crate::abi`]; an instantiation forwards to its
//! `[via ...]` function with the registry given to the macro.

/// Exports the FMI 2.0 C API from this crate, serving the FMUs that
/// `$registry()` (a path to a `fn() -> &'static [FmuEntry]`, absolute or in
/// scope where the macro is invoked) lists. Invoke it once per shared library:
///
/// ```ignore
/// pub mod ffi {
///     fmi_layer::export_fmi2!(crate::fmus::registry);
/// }
/// ```
#[macro_export]
macro_rules! export_fmi2 {
    ($registry:path) => {
        $crate::__export_standard!(fmi2_symbols, fmi2_registry, Fmi2, $registry);
        pub use self::fmi2_symbols::*;
    };
}

/// Exports the FMI 3.0 C API (every function of `fmi3Functions.h`) from
/// this crate, serving the FMUs that `$registry()` lists, as
/// [`crate::export_fmi2!`] does for FMI 2.0. Both may be invoked in one library:
///
/// ```ignore
/// pub mod ffi {
///     fmi_layer::export_fmi2!(crate::fmus::registry);
///     fmi_layer::export_fmi3!(crate::fmus::registry);
/// }
/// ```
#[macro_export]
macro_rules! export_fmi3 {
    ($registry:path) => {
        $crate::__export_standard!(fmi3_symbols, fmi3_registry, Fmi3, $registry);
    };
}

/// The symbols of one standard in module `$module` (`#[no_mangle]`:
/// exported whatever the module), `$registry` called through `$bound`.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_standard {
    ($module:ident, $bound:ident, $api:ident, $registry:path) => {
        fn $bound() -> &'static [$crate::FmuEntry] {
            $registry()
        }

        #[doc = concat!("The ", stringify!($api), " symbols (`#[no_mangle]`: exported whatever the module).")]
        pub mod $module {
            #![allow(unused_imports)]
            use $crate::types::*;
            use ::std::ffi::{c_char, c_int};

            $crate::fmi_surface!([$crate::__export_rows] $api super::$bound);
        }
    };
}

/// The rows of the surface table that belong to standard `$want`.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_rows {
    ({$want:ident $registry:path} $($api:ident $iface:ident $func:ident [$($states:tt)*] $(as $fmi3:ident)?
        fn $name:ident $([via $via:ident($entries:ident, $sink:ident)])?
        ($($arg:ident: $ty:ty),* $(,)?) $(-> $ret:ty)? = $body:expr;)*) => {$(
        $crate::__export_row! {
            $want $api $registry [$($via)?] $name ($($arg: $ty),*) ($($ret)?)
        }
    )*};
}

/// One exported symbol if its row is of the wanted standard.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_row {
    (Fmi2 Fmi2 $($row:tt)*) => { $crate::__export_symbol! { $($row)* } };
    (Fmi3 Fmi3 $($row:tt)*) => { $crate::__export_symbol! { $($row)* } };
    ($want:ident $api:ident $($row:tt)*) => {};
}

/// The `#[no_mangle]` forwarder of one row.
#[doc(hidden)]
#[macro_export]
macro_rules! __export_symbol {
    ($registry:path [] $name:ident ($($arg:ident: $ty:ty),*) ($($ret:ty)?)) => {
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            // SAFETY: the importer's arguments, with the contract of the
            // layer's function of the same name and signature.
            unsafe { $crate::abi::$name($($arg),*) }
        }
    };
    ($registry:path [$via:ident] $name:ident ($($arg:ident: $ty:ty),*) ($($ret:ty)?)) => {
        #[no_mangle]
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        pub unsafe extern "C" fn $name($($arg: $ty),*) $(-> $ret)? {
            // SAFETY: the importer's arguments, with the contract of the
            // layer's instantiation function, over this library's registry.
            unsafe { $crate::abi::$via($registry(), $($arg,)* None) }
        }
    };
}
