//! What drives a simulation's MFCs: the excitation (replaced, or shaped by an input shaper at
//! t = 0) or a controller's held output, plus an outside input, each change's jump booked as
//! the exciters' work.

use super::Simulation;
use crate::excitation::Excitation;

impl Simulation {
    /// Holds a controller's output `u_v` V on both MFCs from the next step on (a sample of a
    /// loop; None: the excitation drives again). The springs' energy jump at the current state
    /// is the exciters' work.
    pub fn hold_command(&mut self, u_v: Option<f64>) {
        let before = self.elastic_energy_j(self.drive.effective_v(self.time_s));
        self.drive.hold_command(u_v);
        let after = self.elastic_energy_j(self.drive.effective_v(self.time_s));
        self.ledger.exciter_work_j += after - before;
    }

    /// Adds an outside input of `v` V to what drives the MFCs (the excitation, or a held
    /// command) from the next step on — a co-simulation's input; the springs' energy jump at
    /// the current state is the exciters' work.
    pub fn set_input_offset_v(&mut self, v: f64) {
        let before = self.elastic_energy_j(self.drive.effective_v(self.time_s));
        self.drive.set_input_offset(v);
        let after = self.elastic_energy_j(self.drive.effective_v(self.time_s));
        self.ledger.exciter_work_j += after - before;
    }

    /// Shapes the command by `train` (None: unshaped) and restarts the run's clock, ledgers
    /// and recorder at the current state (call it at t = 0, before the first step).
    pub fn set_command_shaper(&mut self, train: Option<crate::excitation::ImpulseTrain>) {
        let signal = self.drive.excitation().clone().shaped(train);
        self.drive.set_excitation(signal);
        self.start();
    }

    /// The input signal.
    pub fn excitation(&self) -> &Excitation {
        self.drive.excitation()
    }

    /// Replaces the input signal (takes effect from the next step); a voltage that jumps with
    /// the switch is the exciters' work on the springs, counted in the energy ledger.
    pub fn set_excitation(&mut self, excitation: Excitation) {
        let before = self.elastic_energy_j(self.drive.effective_v(self.time_s));
        self.drive.set_excitation(excitation);
        let after = self.elastic_energy_j(self.drive.effective_v(self.time_s));
        self.ledger.exciter_work_j += after - before;
    }
}
