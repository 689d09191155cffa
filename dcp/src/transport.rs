//! UDP_IPv4 transport over `std::net::UdpSocket`, with optional fault injection on sends.

use std::io;
use std::net::{SocketAddr, UdpSocket};
use std::time::{Duration, Instant};

/// Largest datagram read; DCP over UDP_IPv4 allows up to 65507 bytes.
pub const MAX_DATAGRAM: usize = 65507;

/// SplitMix64: a small, seedable, deterministic PRNG (no dependency needed).
#[derive(Debug, Clone)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// A generator with the given seed.
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }

    /// Next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Fault injection on outgoing datagrams, for tests. Probabilities are per datagram, in [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct FaultConfig {
    /// PRNG seed: the same seed gives the same faults for the same traffic.
    pub seed: u64,
    /// Probability that a datagram is not sent.
    pub drop: f64,
    /// Probability that a datagram is held back for a random time in `0..=max_delay`
    /// (later datagrams overtake it: reordering).
    pub delay: f64,
    /// Upper bound of an injected delay.
    pub max_delay: Duration,
    /// Probability that a datagram is sent twice.
    pub duplicate: f64,
}

impl FaultConfig {
    /// No faults.
    pub fn none() -> FaultConfig {
        FaultConfig {
            seed: 0,
            drop: 0.0,
            delay: 0.0,
            max_delay: Duration::ZERO,
            duplicate: 0.0,
        }
    }

    fn is_active(&self) -> bool {
        self.drop > 0.0 || self.delay > 0.0 || self.duplicate > 0.0
    }
}

impl Default for FaultConfig {
    fn default() -> FaultConfig {
        FaultConfig::none()
    }
}

/// Counts of injected faults.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct FaultCounts {
    /// Datagrams handed to [`Link::send_to`].
    pub offered: u64,
    /// Dropped.
    pub dropped: u64,
    /// Delayed.
    pub delayed: u64,
    /// Duplicated.
    pub duplicated: u64,
}

/// A UDP socket plus the fault injector and the queue of delayed datagrams.
#[derive(Debug)]
pub struct Link {
    socket: UdpSocket,
    faults: FaultConfig,
    rng: SplitMix64,
    delayed: Vec<(Instant, Vec<u8>, SocketAddr)>,
    counts: FaultCounts,
}

impl Link {
    /// Binds `addr` (use port 0 for an ephemeral port).
    pub fn bind(addr: SocketAddr, faults: FaultConfig) -> io::Result<Link> {
        let socket = UdpSocket::bind(addr)?;
        Ok(Link::new(socket, faults))
    }

    /// Wraps a bound socket.
    pub fn new(socket: UdpSocket, faults: FaultConfig) -> Link {
        let rng = SplitMix64::new(faults.seed);
        Link {
            socket,
            faults,
            rng,
            delayed: Vec::new(),
            counts: FaultCounts::default(),
        }
    }

    /// The bound address.
    pub fn local_addr(&self) -> io::Result<SocketAddr> {
        self.socket.local_addr()
    }

    /// The socket (for `try_clone`, timeouts).
    pub fn socket(&self) -> &UdpSocket {
        &self.socket
    }

    /// Counts of injected faults so far.
    pub fn fault_counts(&self) -> FaultCounts {
        self.counts
    }

    /// Sends one datagram, subject to fault injection.
    pub fn send_to(&mut self, bytes: &[u8], to: SocketAddr) -> io::Result<()> {
        self.counts.offered += 1;
        if !self.faults.is_active() {
            return self.socket.send_to(bytes, to).map(|_| ());
        }
        if self.rng.next_f64() < self.faults.drop {
            self.counts.dropped += 1;
            return Ok(());
        }
        let copies = if self.rng.next_f64() < self.faults.duplicate {
            self.counts.duplicated += 1;
            2
        } else {
            1
        };
        for _ in 0..copies {
            if self.rng.next_f64() < self.faults.delay {
                self.counts.delayed += 1;
                let nanos = self.faults.max_delay.as_nanos() as f64 * self.rng.next_f64();
                let due = Instant::now() + Duration::from_nanos(nanos as u64);
                self.delayed.push((due, bytes.to_vec(), to));
            } else {
                self.socket.send_to(bytes, to)?;
            }
        }
        Ok(())
    }

    /// Sends the delayed datagrams that are due.
    pub fn flush_due(&mut self) -> io::Result<()> {
        if self.delayed.is_empty() {
            return Ok(());
        }
        let now = Instant::now();
        let mut i = 0;
        while i < self.delayed.len() {
            if self.delayed[i].0 <= now {
                let (_, bytes, to) = self.delayed.swap_remove(i);
                self.socket.send_to(&bytes, to)?;
            } else {
                i += 1;
            }
        }
        Ok(())
    }

    /// When the next delayed datagram is due.
    pub fn next_due(&self) -> Option<Instant> {
        self.delayed.iter().map(|d| d.0).min()
    }

    /// Receives one datagram, waiting at most `timeout`. `Ok(None)` on timeout. Sends delayed
    /// datagrams that became due first.
    ///
    /// A socket read timeout (SO_RCVTIMEO) is counted in kernel ticks: a wait of 100 us lasts 4 to
    /// 12 ms on a kernel of 250 Hz, which made every drain of an SRT master's queue cost a tick
    /// and the master fall behind the rig for good (issue 20, finding 14). So a wait shorter than
    /// [`SHORT_WAIT`] polls the socket without blocking, sleeping (a high-resolution timer) in
    /// between; a zero wait is one poll. (The polls switch the socket to non-blocking and back:
    /// a clone of it must not be read elsewhere meanwhile; the master reads its socket alone.)
    pub fn recv_timeout(
        &mut self,
        timeout: Duration,
        buf: &mut [u8],
    ) -> io::Result<Option<(usize, SocketAddr)>> {
        self.flush_due()?;
        let mut wait = timeout;
        if let Some(due) = self.next_due() {
            wait = wait.min(
                due.saturating_duration_since(Instant::now())
                    .max(Duration::from_micros(200)),
            );
        }
        if wait < SHORT_WAIT {
            return self.poll(wait, buf);
        }
        self.socket.set_read_timeout(Some(wait))?;
        received(self.socket.recv_from(buf))
    }

    /// Non-blocking reads until one succeeds or `wait` is over.
    fn poll(&mut self, wait: Duration, buf: &mut [u8]) -> io::Result<Option<(usize, SocketAddr)>> {
        let until = Instant::now() + wait;
        self.socket.set_nonblocking(true)?;
        let got = loop {
            match received(self.socket.recv_from(buf)) {
                Ok(None) if Instant::now() < until => {
                    let left = until.saturating_duration_since(Instant::now());
                    std::thread::sleep(left.min(POLL_INTERVAL));
                }
                other => break other,
            }
        };
        self.socket.set_nonblocking(false)?;
        got
    }
}

/// Waits shorter than this poll (see [`Link::recv_timeout`]).
pub const SHORT_WAIT: Duration = Duration::from_millis(20);
const POLL_INTERVAL: Duration = Duration::from_micros(100);

fn received(result: io::Result<(usize, SocketAddr)>) -> io::Result<Option<(usize, SocketAddr)>> {
    match result {
        Ok((n, from)) => Ok(Some((n, from))),
        Err(e)
            if matches!(
                e.kind(),
                io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut
            ) =>
        {
            Ok(None)
        }
        // On some platforms an ICMP port-unreachable for an earlier send shows up here.
        Err(e) if e.kind() == io::ErrorKind::ConnectionReset => Ok(None),
        Err(e) => Err(e),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prng_is_deterministic_and_uniform_enough() {
        let mut a = SplitMix64::new(42);
        let mut b = SplitMix64::new(42);
        let xs: Vec<f64> = (0..10_000).map(|_| a.next_f64()).collect();
        assert!(xs.iter().all(|x| (0.0..1.0).contains(x)));
        assert_eq!(xs[17], {
            for _ in 0..17 {
                b.next_f64();
            }
            b.next_f64()
        });
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        assert!((mean - 0.5).abs() < 0.02, "{mean}");
    }

    #[test]
    fn faults_drop_delay_and_duplicate_at_about_their_rates() {
        let rx = UdpSocket::bind("127.0.0.1:0").unwrap();
        let to = rx.local_addr().unwrap();
        let faults = FaultConfig {
            seed: 7,
            drop: 0.2,
            delay: 0.1,
            max_delay: Duration::from_millis(2),
            duplicate: 0.1,
        };
        let mut link = Link::bind("127.0.0.1:0".parse().unwrap(), faults).unwrap();
        for i in 0..1000u32 {
            link.send_to(&i.to_le_bytes(), to).unwrap();
        }
        let c = link.fault_counts();
        assert_eq!(c.offered, 1000);
        assert!((150..250).contains(&c.dropped), "{c:?}");
        assert!((50..150).contains(&c.duplicated), "{c:?}");
        assert!(c.delayed > 30, "{c:?}");
        std::thread::sleep(Duration::from_millis(5));
        link.flush_due().unwrap();
        assert_eq!(link.next_due(), None);
    }
}
