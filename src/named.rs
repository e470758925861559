//! Enums spelled by name in files and messages (scene keys, solver statuses): one list of
//! `variant => "spelling"` pairs per enum gives its spelling, its parser and its `Display`, so the
//! parser, the writers and the error messages cannot disagree.

/// Spellings shared by the parser, the writer and the error messages.
pub(crate) trait Named: Sized + Copy + 'static {
    const ALL: &'static [Self];
    fn name(self) -> &'static str;
}

/// `ALL`, `as_str`, `from_name`, [`Named`] and `Display` of an enum from its variants and their
/// spellings: `named_enum!(Theory { Mindlin => "mindlin", Kirchhoff => "kirchhoff" });`.
macro_rules! named_enum {
    ($ty:ident { $($var:ident => $name:literal),+ $(,)? }) => {
        impl $ty {
            /// Every variant, in the order the documentation lists them.
            pub const ALL: &'static [$ty] = &[$($ty::$var),+];

            /// The spelling used in scene and result files.
            pub fn as_str(self) -> &'static str {
                match self {
                    $($ty::$var => $name),+
                }
            }

            /// The variant spelled `name`, if any.
            pub fn from_name(name: &str) -> Option<Self> {
                match name {
                    $($name => Some($ty::$var),)+
                    _ => None,
                }
            }
        }

        impl $crate::named::Named for $ty {
            const ALL: &'static [Self] = $ty::ALL;
            fn name(self) -> &'static str {
                self.as_str()
            }
        }

        impl std::fmt::Display for $ty {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

pub(crate) use named_enum;
