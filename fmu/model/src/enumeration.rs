//! Enumerations: Rust enums whose items a host sees by name (`thrust_model = "table"`),
//! each declared once with [`enumerated!`](crate::enumerated), its items' names, values and
//! descriptions beside the variants.

/// A set of named integer values.
#[derive(Debug, PartialEq)]
pub struct Enumeration {
    /// The type's name in a model description.
    pub name: &'static str,
    pub items: &'static [Item],
}

#[derive(Debug, PartialEq)]
pub struct Item {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

impl Enumeration {
    pub fn item(&self, value: i32) -> Option<&'static Item> {
        self.items.iter().find(|i| i.value == value)
    }
}

/// A Rust enum that a table row declares as an [`Enumeration`].
pub trait Enumerated: Copy + Sized + 'static {
    const TYPE: &'static Enumeration;
    fn from_i32(v: i32) -> Option<Self>;
    fn to_i32(self) -> i32;
}

/// A Rust enum with its [`Enumeration`] (the items' names, values and descriptions a host
/// sees) and its [`Enumerated`] conversions, from one list of variants.
#[macro_export]
macro_rules! enumerated {
    (
        $(#[$meta:meta])* $ty:ident as $type_name:literal {
            $($(#[$vmeta:meta])* $variant:ident = $value:literal, $item:literal, $desc:literal;)+
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq)]
        pub enum $ty {
            $($(#[$vmeta])* $variant = $value,)+
        }

        impl $crate::enumeration::Enumerated for $ty {
            const TYPE: &'static $crate::enumeration::Enumeration = &$crate::enumeration::Enumeration {
                name: $type_name,
                items: &[$($crate::enumeration::Item { name: $item, value: $value, description: $desc },)+],
            };

            fn from_i32(v: i32) -> Option<Self> {
                [$(Self::$variant),+].into_iter().find(|m| *m as i32 == v)
            }

            fn to_i32(self) -> i32 {
                self as i32
            }
        }
    };
}
