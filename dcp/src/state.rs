//! The slave state machine of DCP.md §3 as one table, checked by one function.
//!
//! [`TRANSITIONS`] lists every state change: those caused by an STC PDU and the automatic ones
//! (`Event::Done`, when the work of a transient state is finished, and `Event::Error`).
//! [`ACCEPTED`] lists the PDUs that are accepted without a state change. [`check`] is the
//! single guard the slave calls for every PDU.

use crate::types::{OpMode, PduType, StateId};

/// What moves the state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Event {
    /// An STC PDU (its type).
    Pdu(PduType),
    /// The transient state finished its work (PREPARING → PREPARED, COMPUTING → COMPUTED, …).
    /// For SYNCHRONIZING this is "start_time reached" (immediately in NRT).
    Done,
    /// Heartbeat missed or the model failed.
    Error,
}

/// Target of a transition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    /// A fixed state.
    To(StateId),
    /// Back to the state the last STC_do_step came from (SENDING_D → SYNCHRONIZING,
    /// SYNCHRONIZED or RUNNING).
    StepOrigin,
}

/// One row of the transition table.
#[derive(Debug, Clone, Copy)]
pub struct Transition {
    /// States in which the event is accepted.
    pub from: &'static [StateId],
    /// The event.
    pub event: Event,
    /// The state entered.
    pub to: Target,
    /// Operating modes in which the row applies (`None`: all).
    pub modes: Option<&'static [OpMode]>,
}

use StateId::*;

/// The states from `from` through `through` in wire order (StateId values are consecutive).
const fn states(from: StateId, through: StateId) -> &'static [StateId] {
    let (_, tail) = StateId::ALL.split_at(from as usize);
    tail.split_at(through as usize - from as usize + 1).0
}

/// States from PREPARING through SENDING_D: where STC_stop is accepted.
const PREPARING_TO_SENDING_D: &[StateId] = states(PREPARING, SENDING_D);
/// States in which an error (heartbeat missed, model failure) moves the slave to ERROR_HANDLING.
const ERROR_SOURCES: &[StateId] = states(CONFIGURATION, STOPPING);

const NRT: Option<&[OpMode]> = Some(&[OpMode::NRT]);

/// Every state change of the slave (DCP.md §3).
pub const TRANSITIONS: &[Transition] = &[
    t(&[ALIVE], Event::Pdu(PduType::STC_register), CONFIGURATION),
    t(
        &[CONFIGURATION, STOPPED, ERROR_RESOLVED],
        Event::Pdu(PduType::STC_deregister),
        ALIVE,
    ),
    t(
        &[CONFIGURATION],
        Event::Pdu(PduType::STC_prepare),
        PREPARING,
    ),
    t(&[PREPARING], Event::Done, PREPARED),
    t(&[PREPARED], Event::Pdu(PduType::STC_configure), CONFIGURING),
    t(&[CONFIGURING], Event::Done, CONFIGURED),
    t(
        &[CONFIGURED],
        Event::Pdu(PduType::STC_initialize),
        INITIALIZING,
    ),
    t(&[INITIALIZING], Event::Done, INITIALIZED),
    t(
        &[INITIALIZED],
        Event::Pdu(PduType::STC_send_outputs),
        SENDING_I,
    ),
    t(&[SENDING_I], Event::Done, CONFIGURED),
    t(&[CONFIGURED], Event::Pdu(PduType::STC_run), SYNCHRONIZING),
    t(&[SYNCHRONIZING], Event::Done, SYNCHRONIZED),
    t(&[SYNCHRONIZED], Event::Pdu(PduType::STC_run), RUNNING),
    nrt(t(
        &[SYNCHRONIZING, SYNCHRONIZED, RUNNING],
        Event::Pdu(PduType::STC_do_step),
        COMPUTING,
    )),
    nrt(t(&[COMPUTING], Event::Done, COMPUTED)),
    nrt(t(
        &[COMPUTED],
        Event::Pdu(PduType::STC_send_outputs),
        SENDING_D,
    )),
    nrt(Transition {
        to: Target::StepOrigin,
        ..t(&[SENDING_D], Event::Done, SENDING_D)
    }),
    t(
        PREPARING_TO_SENDING_D,
        Event::Pdu(PduType::STC_stop),
        STOPPING,
    ),
    t(&[STOPPING], Event::Done, STOPPED),
    t(
        &[STOPPED, ERROR_RESOLVED],
        Event::Pdu(PduType::STC_reset),
        CONFIGURATION,
    ),
    t(ERROR_SOURCES, Event::Error, ERROR_HANDLING),
    t(&[ERROR_HANDLING], Event::Done, ERROR_RESOLVED),
];

const fn t(from: &'static [StateId], event: Event, to: StateId) -> Transition {
    Transition {
        from,
        event,
        to: Target::To(to),
        modes: None,
    }
}

/// A row that applies in NRT only.
const fn nrt(row: Transition) -> Transition {
    Transition { modes: NRT, ..row }
}

/// Which states accept a PDU that does not change the state.
#[derive(Debug, Clone, Copy)]
pub struct Accepted {
    /// PDU type.
    pub pdu: PduType,
    /// States in which it is accepted.
    pub states: &'static [StateId],
}

const ALL_STATES: &[StateId] = StateId::ALL;
const ALL_BUT_ALIVE: &[StateId] = states(CONFIGURATION, ERROR_RESOLVED);
/// CONFIGURED through STOPPED, and both error states.
const DATA_STATES: &[StateId] = states(CONFIGURED, ERROR_RESOLVED);

/// PDUs accepted without a state change (DCP.md §3 "Accepted per state").
pub const ACCEPTED: &[Accepted] = &[
    a(PduType::CFG_time_res, &[CONFIGURATION]),
    a(PduType::CFG_steps, &[CONFIGURATION]),
    a(PduType::CFG_input, &[CONFIGURATION]),
    a(PduType::CFG_output, &[CONFIGURATION]),
    a(PduType::CFG_clear, &[CONFIGURATION]),
    a(PduType::CFG_target_network_information, &[CONFIGURATION]),
    a(PduType::CFG_source_network_information, &[CONFIGURATION]),
    a(PduType::CFG_parameter, &[CONFIGURATION]),
    a(PduType::CFG_tunable_parameter, &[CONFIGURATION]),
    a(PduType::CFG_param_network_information, &[CONFIGURATION]),
    a(PduType::CFG_logging, &[CONFIGURATION]),
    a(PduType::CFG_scope, &[CONFIGURATION]),
    a(PduType::INF_state, ALL_STATES),
    a(PduType::INF_log, ALL_BUT_ALIVE),
    a(PduType::INF_error, &[ERROR_HANDLING, ERROR_RESOLVED]),
    a(PduType::DAT_input_output, DATA_STATES),
    a(PduType::DAT_parameter, DATA_STATES),
];

const fn a(pdu: PduType, states: &'static [StateId]) -> Accepted {
    Accepted { pdu, states }
}

/// Outcome of [`check`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Accepted, the state changes.
    Change(Target),
    /// Accepted, the state stays.
    Stay,
    /// Not allowed in this state (PROTOCOL_ERROR_PDU_NOT_ALLOWED_IN_THIS_STATE).
    NotAllowed,
}

/// The one guard: may `event` happen in `state` under `mode`, and where does it lead?
pub fn check(state: StateId, event: Event, mode: OpMode) -> Verdict {
    for row in TRANSITIONS {
        if row.event == event
            && row.from.contains(&state)
            && row.modes.is_none_or(|modes| modes.contains(&mode))
        {
            return Verdict::Change(row.to);
        }
    }
    if let Event::Pdu(pdu) = event
        && ACCEPTED
            .iter()
            .any(|a| a.pdu == pdu && a.states.contains(&state))
    {
        return Verdict::Stay;
    }
    Verdict::NotAllowed
}

/// Is `state` one where the slave does work on its own before it may move on (PREPARING, …)?
pub fn is_transient(state: StateId, mode: OpMode) -> bool {
    matches!(check(state, Event::Done, mode), Verdict::Change(_))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pdu(t: PduType) -> Event {
        Event::Pdu(t)
    }

    #[test]
    fn state_spans_are_the_listed_states() {
        assert_eq!(
            PREPARING_TO_SENDING_D,
            &[
                PREPARING,
                PREPARED,
                CONFIGURING,
                CONFIGURED,
                INITIALIZING,
                INITIALIZED,
                SENDING_I,
                SYNCHRONIZING,
                SYNCHRONIZED,
                RUNNING,
                COMPUTING,
                COMPUTED,
                SENDING_D
            ]
        );
        assert_eq!(ERROR_SOURCES.len(), 15);
        assert_eq!(ERROR_SOURCES.last(), Some(&STOPPING));
        assert_eq!(ALL_BUT_ALIVE, &StateId::ALL[1..]);
        assert_eq!(DATA_STATES.first(), Some(&CONFIGURED));
        assert_eq!(DATA_STATES.len(), 14);
        for (i, s) in StateId::ALL.iter().enumerate() {
            assert_eq!(s.value() as usize, i, "states() indexes ALL by value");
        }
    }

    #[test]
    fn nrt_session_path_is_legal() {
        let m = OpMode::NRT;
        let path: &[(StateId, Event, StateId)] = &[
            (ALIVE, pdu(PduType::STC_register), CONFIGURATION),
            (CONFIGURATION, pdu(PduType::STC_prepare), PREPARING),
            (PREPARING, Event::Done, PREPARED),
            (PREPARED, pdu(PduType::STC_configure), CONFIGURING),
            (CONFIGURING, Event::Done, CONFIGURED),
            (CONFIGURED, pdu(PduType::STC_initialize), INITIALIZING),
            (INITIALIZING, Event::Done, INITIALIZED),
            (INITIALIZED, pdu(PduType::STC_send_outputs), SENDING_I),
            (SENDING_I, Event::Done, CONFIGURED),
            (CONFIGURED, pdu(PduType::STC_run), SYNCHRONIZING),
            (SYNCHRONIZING, Event::Done, SYNCHRONIZED),
            (SYNCHRONIZED, pdu(PduType::STC_run), RUNNING),
            (RUNNING, pdu(PduType::STC_do_step), COMPUTING),
            (COMPUTING, Event::Done, COMPUTED),
            (COMPUTED, pdu(PduType::STC_send_outputs), SENDING_D),
            (RUNNING, pdu(PduType::STC_stop), STOPPING),
            (STOPPING, Event::Done, STOPPED),
            (STOPPED, pdu(PduType::STC_reset), CONFIGURATION),
            (STOPPED, pdu(PduType::STC_deregister), ALIVE),
            (CONFIGURATION, pdu(PduType::STC_deregister), ALIVE),
            (RUNNING, Event::Error, ERROR_HANDLING),
            (ERROR_HANDLING, Event::Done, ERROR_RESOLVED),
            (ERROR_RESOLVED, pdu(PduType::STC_reset), CONFIGURATION),
            (ERROR_RESOLVED, pdu(PduType::STC_deregister), ALIVE),
        ];
        for &(from, event, to) in path {
            assert_eq!(
                check(from, event, m),
                Verdict::Change(Target::To(to)),
                "{from} {event:?}"
            );
        }
        assert_eq!(
            check(SENDING_D, Event::Done, m),
            Verdict::Change(Target::StepOrigin)
        );
    }

    #[test]
    fn illegal_transitions_are_refused() {
        let m = OpMode::NRT;
        let refused: &[(StateId, PduType)] = &[
            (ALIVE, PduType::STC_prepare),
            (ALIVE, PduType::INF_log),
            (ALIVE, PduType::CFG_time_res),
            (CONFIGURATION, PduType::STC_stop),
            (CONFIGURATION, PduType::STC_register),
            (CONFIGURATION, PduType::STC_run),
            (CONFIGURATION, PduType::DAT_input_output),
            (CONFIGURATION, PduType::INF_error),
            (PREPARED, PduType::CFG_input),
            (PREPARED, PduType::DAT_input_output),
            (CONFIGURED, PduType::STC_do_step),
            (CONFIGURED, PduType::STC_send_outputs),
            (CONFIGURED, PduType::STC_deregister),
            (RUNNING, PduType::STC_send_outputs),
            (RUNNING, PduType::STC_reset),
            (RUNNING, PduType::STC_deregister),
            (RUNNING, PduType::CFG_clear),
            (COMPUTED, PduType::STC_do_step),
            (STOPPED, PduType::STC_stop),
            (STOPPED, PduType::STC_run),
            (ERROR_RESOLVED, PduType::STC_stop),
        ];
        for &(state, t) in refused {
            assert_eq!(check(state, pdu(t), m), Verdict::NotAllowed, "{state} {t}");
        }
        assert_eq!(check(ALIVE, Event::Error, m), Verdict::NotAllowed);
        assert_eq!(check(ERROR_RESOLVED, Event::Error, m), Verdict::NotAllowed);
    }

    #[test]
    fn do_step_exists_only_in_nrt() {
        for mode in [OpMode::SRT, OpMode::HRT] {
            assert_eq!(
                check(RUNNING, pdu(PduType::STC_do_step), mode),
                Verdict::NotAllowed
            );
        }
        assert!(matches!(
            check(SYNCHRONIZED, pdu(PduType::STC_do_step), OpMode::NRT),
            Verdict::Change(_)
        ));
    }

    #[test]
    fn accepted_without_change() {
        let m = OpMode::NRT;
        for s in StateId::ALL {
            assert_eq!(check(*s, pdu(PduType::INF_state), m), Verdict::Stay);
        }
        assert_eq!(
            check(CONFIGURATION, pdu(PduType::CFG_output), m),
            Verdict::Stay
        );
        assert_eq!(
            check(RUNNING, pdu(PduType::DAT_input_output), m),
            Verdict::Stay
        );
        assert_eq!(
            check(ERROR_RESOLVED, pdu(PduType::INF_error), m),
            Verdict::Stay
        );
        assert_eq!(
            check(STOPPED, pdu(PduType::DAT_input_output), m),
            Verdict::Stay
        );
    }

    #[test]
    fn stop_is_accepted_from_preparing_through_sending_d() {
        for s in StateId::ALL {
            let legal = (PREPARING.value()..=SENDING_D.value()).contains(&s.value());
            let verdict = check(*s, pdu(PduType::STC_stop), OpMode::SRT);
            assert_eq!(
                verdict == Verdict::Change(Target::To(STOPPING)),
                legal,
                "{s}"
            );
        }
    }

    #[test]
    fn transient_states() {
        let transient: Vec<StateId> = StateId::ALL
            .iter()
            .copied()
            .filter(|s| is_transient(*s, OpMode::NRT))
            .collect();
        assert_eq!(
            transient,
            vec![
                PREPARING,
                CONFIGURING,
                INITIALIZING,
                SENDING_I,
                SYNCHRONIZING,
                COMPUTING,
                SENDING_D,
                STOPPING,
                ERROR_HANDLING
            ]
        );
    }
}
