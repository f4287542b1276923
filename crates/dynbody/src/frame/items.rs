//! Which elements of a frame's state are initialized (JEOD `RefFrameItems`).

use serde::{Deserialize, Serialize};

/// One element of a state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum StateItem {
    /// Position of the origin.
    Position,
    /// Velocity of the origin.
    Velocity,
    /// Orientation (attitude).
    Attitude,
    /// Angular velocity (attitude rate).
    Rate,
}

impl StateItem {
    /// The propagation order of spec Table 3.1: orientation (no constraint), angular
    /// velocity (needs orientation), position (needs orientation), velocity (needs
    /// orientation and angular velocity).
    pub const PROPAGATION_ORDER: [StateItem; 4] = [
        StateItem::Attitude,
        StateItem::Rate,
        StateItem::Position,
        StateItem::Velocity,
    ];

    /// What must already be known to propagate this item (spec Table 3.1).
    pub fn prerequisites(self) -> StateItems {
        match self {
            StateItem::Attitude => StateItems::NONE,
            StateItem::Rate | StateItem::Position => StateItems::ATTITUDE,
            StateItem::Velocity => StateItems::ATTITUDE.with(StateItems::RATE),
        }
    }

    /// The one-item set.
    pub fn as_set(self) -> StateItems {
        match self {
            StateItem::Position => StateItems::POSITION,
            StateItem::Velocity => StateItems::VELOCITY,
            StateItem::Attitude => StateItems::ATTITUDE,
            StateItem::Rate => StateItems::RATE,
        }
    }

    /// `"position"`, `"velocity"`, `"attitude"`, `"rate"`.
    pub fn name(self) -> &'static str {
        match self {
            StateItem::Position => "position",
            StateItem::Velocity => "velocity",
            StateItem::Attitude => "attitude",
            StateItem::Rate => "rate",
        }
    }

    pub(crate) fn index(self) -> usize {
        match self {
            StateItem::Position => 0,
            StateItem::Velocity => 1,
            StateItem::Attitude => 2,
            StateItem::Rate => 3,
        }
    }
}

/// A set of state items (a 4-bit set; written out rather than pulling in a bit-flag crate
/// for four constants).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub struct StateItems(u8);

impl StateItems {
    /// No item.
    pub const NONE: StateItems = StateItems(0);
    /// Position only.
    pub const POSITION: StateItems = StateItems(1);
    /// Velocity only.
    pub const VELOCITY: StateItems = StateItems(2);
    /// Attitude only.
    pub const ATTITUDE: StateItems = StateItems(4);
    /// Rate only.
    pub const RATE: StateItems = StateItems(8);
    /// Position and velocity.
    pub const TRANSLATIONAL: StateItems = StateItems(3);
    /// Attitude and rate.
    pub const ROTATIONAL: StateItems = StateItems(12);
    /// All four.
    pub const ALL: StateItems = StateItems(15);

    /// The union.
    pub const fn with(self, other: StateItems) -> StateItems {
        StateItems(self.0 | other.0)
    }

    /// Without the items of `other`.
    pub const fn without(self, other: StateItems) -> StateItems {
        StateItems(self.0 & !other.0)
    }

    /// True when every item of `other` is in `self`.
    pub const fn contains(self, other: StateItems) -> bool {
        self.0 & other.0 == other.0
    }

    /// True when empty.
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// The items, in the order position, velocity, attitude, rate.
    pub fn iter(self) -> impl Iterator<Item = StateItem> {
        [
            StateItem::Position,
            StateItem::Velocity,
            StateItem::Attitude,
            StateItem::Rate,
        ]
        .into_iter()
        .filter(move |i| self.contains(i.as_set()))
    }

    /// Parses `"position"`, `"velocity"`, `"attitude"`, `"rate"`, `"translational"`,
    /// `"rotational"`, `"all"` (a list's union is the caller's job).
    pub fn from_name(name: &str) -> Option<StateItems> {
        Some(match name.trim().to_ascii_lowercase().as_str() {
            "position" => StateItems::POSITION,
            "velocity" => StateItems::VELOCITY,
            "attitude" | "orientation" => StateItems::ATTITUDE,
            "rate" | "angular_velocity" | "ang_vel" => StateItems::RATE,
            "translational" => StateItems::TRANSLATIONAL,
            "rotational" => StateItems::ROTATIONAL,
            "all" => StateItems::ALL,
            _ => return None,
        })
    }
}

impl std::fmt::Display for StateItems {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.is_empty() {
            return f.write_str("none");
        }
        let mut first = true;
        for item in self.iter() {
            if !first {
                f.write_str(", ")?;
            }
            f.write_str(item.name())?;
            first = false;
        }
        Ok(())
    }
}
