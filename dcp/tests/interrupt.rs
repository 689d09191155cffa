//! Issue 20 finding 15: Ctrl-C during a rig run ended it with "receiving from slave: Interrupted
//! system call (os error 4)", exit 1, instead of the host's "interrupted at t = ...", 130. A signal
//! interrupts a socket wait with a timeout (SO_RCVTIMEO) even under SA_RESTART; the master waits
//! on for the rest of its time instead of failing.

use std::net::UdpSocket;
use std::time::{Duration, Instant};

use dcp::master::{DcpMaster, MasterConfig};
use dcp::pdu::Uuid;

#[test]
fn a_signal_during_a_socket_wait_is_not_an_error_of_the_link() {
    // A handler, as pamsim's (ctrlc, SA_RESTART): the signal does not end the test process.
    ctrlc::set_handler(|| {}).unwrap();
    // A slave that never answers: the master waits in recv for its whole timeout.
    let silent = UdpSocket::bind("127.0.0.1:0").unwrap();
    let mut config = MasterConfig::new(
        silent.local_addr().unwrap(),
        Uuid::parse("5a1c0e1e-7a3d-4c2b-9f4e-0a6d2b8c9e11").unwrap(),
        vec![],
        vec![],
    );
    // Waits above the transport's polling threshold block in recvfrom with a socket timeout.
    config.retry_interval = Duration::from_millis(400);
    config.timeout = Duration::from_millis(1200);
    let (sender, receiver) = std::sync::mpsc::channel();
    let waiting = std::thread::spawn(move || {
        sender.send(nix::sys::pthread::pthread_self()).unwrap();
        let mut master = DcpMaster::new(config).unwrap();
        let began = Instant::now();
        (master.register().unwrap_err().to_string(), began.elapsed())
    });
    let thread = receiver.recv().unwrap();
    for _ in 0..5 {
        std::thread::sleep(Duration::from_millis(150));
        nix::sys::pthread::pthread_kill(thread, nix::sys::signal::Signal::SIGINT).unwrap();
    }
    let (error, waited) = waiting.join().unwrap();
    assert!(!error.contains("Interrupted"), "{error}");
    assert!(error.contains("timed out"), "{error}");
    assert!(waited >= Duration::from_millis(1100), "{waited:?}: {error}");
}
