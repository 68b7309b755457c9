//! Errors of the flare pass, shared by the main and render worlds: each distinct message is
//! logged once (as `flarefit: MESSAGE`) and kept for the game (or the headless driver) to
//! read.

use std::collections::BTreeSet;
use std::sync::{Arc, Mutex};

use bevy_ecs::resource::Resource;

/// The flare pass's errors so far, in the order first met; one clone lives in each world.
#[derive(Resource, Debug, Clone, Default)]
pub struct FlareErrors {
    reported: Arc<Mutex<(Vec<String>, BTreeSet<String>)>>,
}

impl FlareErrors {
    /// Records `message` (logged the first time it is met).
    pub fn report(&self, message: String) {
        let mut guard = match self.reported.lock() {
            Ok(guard) => guard,
            Err(poisoned) => poisoned.into_inner(),
        };
        let (list, seen) = &mut *guard;
        if seen.insert(message.clone()) {
            bevy_log::error!("flarefit: {message}");
            list.push(message);
        }
    }

    /// Every distinct message reported, in the order first met.
    pub fn messages(&self) -> Vec<String> {
        match self.reported.lock() {
            Ok(guard) => guard.0.clone(),
            Err(poisoned) => poisoned.into_inner().0.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_message_is_kept_once_in_order_and_shared_by_clones() {
        let errors = FlareErrors::default();
        let other_world = errors.clone();
        errors.report("b".into());
        other_world.report("a".into());
        errors.report("b".into());
        assert_eq!(other_world.messages(), vec!["b", "a"]);
    }
}
