//! The NAIF ids and canonical names of the bodies of the JPL DE files: [`naif_id`] by name
//! (case-insensitive, with a few aliases) and [`naif_name`] by id.

/// Canonical names of the bodies of the JPL DE files, by NAIF id.
const NAIF_NAMES: [(i32, &str); 21] = [
    (0, "Solar system barycenter"),
    (1, "Mercury barycenter"),
    (2, "Venus barycenter"),
    (3, "Earth-Moon barycenter"),
    (4, "Mars barycenter"),
    (5, "Jupiter barycenter"),
    (6, "Saturn barycenter"),
    (7, "Uranus barycenter"),
    (8, "Neptune barycenter"),
    (9, "Pluto barycenter"),
    (10, "Sun"),
    (199, "Mercury"),
    (299, "Venus"),
    (301, "Moon"),
    (399, "Earth"),
    (499, "Mars"),
    (599, "Jupiter"),
    (699, "Saturn"),
    (799, "Uranus"),
    (899, "Neptune"),
    (999, "Pluto"),
];

/// Other accepted names (after normalization: lower case, `-`/`_` as spaces, single spaces,
/// "barycentre" spelled "barycenter").
const NAIF_ALIASES: [(&str, i32); 4] = [("ssb", 0), ("emb", 3), ("embary", 3), ("earth barycenter", 3)];

fn normalize_name(name: &str) -> String {
    name.to_lowercase()
        .replace(['-', '_'], " ")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// The NAIF id of a body of the JPL DE files by name, case-insensitive (`-`, `_` and spaces
/// are interchangeable): "SSB"/"Solar system barycenter" 0, "Mercury barycenter" 1, …,
/// "Pluto barycenter" 9, "EMB"/"EMBary"/"Earth-Moon barycenter" 3, "Sun" 10, "Mercury" 199,
/// "Venus" 299, "Earth" 399, "Moon" 301, "Mars" 499, "Jupiter" 599, "Saturn" 699,
/// "Uranus" 799, "Neptune" 899, "Pluto" 999. `None` for other names.
pub fn naif_id(name: &str) -> Option<i32> {
    let wanted = normalize_name(name);
    let barycentre = wanted
        .strip_suffix(" barycentre")
        .map(|stem| format!("{stem} barycenter"));
    let wanted = barycentre.unwrap_or(wanted);
    NAIF_NAMES
        .iter()
        .find(|(_, canonical)| normalize_name(canonical) == wanted)
        .map(|&(id, _)| id)
        .or_else(|| {
            NAIF_ALIASES
                .iter()
                .find(|(alias, _)| *alias == wanted)
                .map(|&(_, id)| id)
        })
}

/// The canonical name of a body of the JPL DE files by NAIF id (see [`naif_id`]), e.g.
/// `"Earth-Moon barycenter"` for 3; `None` for other ids.
pub fn naif_name(id: i32) -> Option<&'static str> {
    NAIF_NAMES
        .iter()
        .find(|&&(known, _)| known == id)
        .map(|&(_, name)| name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn naif_names_and_ids() {
        for (name, id) in [
            ("SSB", 0),
            ("solar system barycenter", 0),
            ("Solar_System_Barycentre", 0),
            ("Mercury barycenter", 1),
            ("pluto BARYCENTER", 9),
            ("EMBary", 3),
            ("EMB", 3),
            ("Earth-Moon barycenter", 3),
            ("earth moon barycentre", 3),
            ("Sun", 10),
            ("mercury", 199),
            ("Venus", 299),
            ("EARTH", 399),
            ("Moon", 301),
            ("Mars", 499),
            ("Jupiter", 599),
            ("Saturn", 699),
            ("Uranus", 799),
            ("Neptune", 899),
            ("Pluto", 999),
        ] {
            assert_eq!(naif_id(name), Some(id), "{name}");
        }
        assert_eq!(naif_id("Vulcan"), None);
        assert_eq!(naif_id(""), None);
        for (id, name) in NAIF_NAMES {
            assert_eq!(naif_name(id), Some(name));
            assert_eq!(naif_id(name), Some(id), "{name}");
        }
        assert_eq!(naif_name(42), None);
    }
}
