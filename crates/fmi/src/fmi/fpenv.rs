//! The floating-point environment of every FMI call: the model is written for IEEE 754
//! round-to-nearest with subnormals kept and every exception masked (Rust's and LLVM's
//! assumption too), but a master may call in with another rounding mode, with flush-to-zero /
//! denormals-are-zero, or with exceptions unmasked (numerical libraries and real-time hosts do).
//! [`FpGuard`] puts the model's environment in place on entry to an exported function and gives
//! the caller's back, bit for bit, when the call returns, so that the results are the same bits
//! whatever the master left and the master finds its environment as it was:
//!
//! - x86-64: MXCSR (the SSE unit all f64 arithmetic of the model runs on) is set to `0x1F80`
//!   (exceptions masked, round to nearest, no FTZ, no DAZ) and restored in full, its sticky
//!   exception flags included (the FMU's inexact results do not show in the caller's flags);
//!   in the x87 control word (no model arithmetic runs there) the rounding control is set to
//!   nearest and the exception masks are set, the precision control is left as the caller had it
//!   (64-bit on Linux, 53-bit on Windows), and the word is restored;
//! - aarch64: FPCR's rounding mode, FZ, FZ16, DN, AH, FIZ, NEP and trap enables are cleared, and
//!   FPCR and FPSR (the cumulative flags) are restored;
//! - other targets: nothing (no such target is built).
//!
//! Registers are written only when they differ, so a caller already in the model's environment
//! pays two reads on entry and one on return (and the restore of MXCSR's flags when the call
//! raised one); no code of the model writes the x87 control word, so it is restored only when
//! the guard changed it. The guard is
//! the FFI layer's only inline assembly; the physics stays pure Rust. `tests/fmi_fp_environment.rs`
//! runs the full model under every rounding mode, FTZ, DAZ and unmasked exceptions through both
//! standards and both interfaces, bit for bit against round-to-nearest.

/// The caller's floating-point environment, saved by [`FpGuard::enter`] and restored on drop.
#[must_use = "the caller's environment is restored when the guard is dropped"]
pub struct FpGuard {
    saved: imp::Env,
}

impl FpGuard {
    /// Saves the caller's environment and puts the model's in place.
    #[inline]
    pub fn enter() -> Self {
        Self {
            saved: imp::enter(),
        }
    }
}

impl Drop for FpGuard {
    #[inline]
    fn drop(&mut self) {
        imp::restore(&self.saved);
    }
}

#[cfg(target_arch = "x86_64")]
mod imp {
    use std::arch::asm;

    /// MXCSR of the model: every exception masked (bits 7-12), round to nearest (bits 13-14
    /// clear), no flush-to-zero (bit 15) and no denormals-are-zero (bit 6), no flags.
    pub const MODEL_MXCSR: u32 = 0x1F80;
    /// The control bits of MXCSR (DAZ, masks, rounding, FTZ), above the six flags.
    const MXCSR_CONTROL: u32 = 0xFFC0;
    /// The x87 control word's rounding control (bits 10-11) and exception masks (bits 0-5).
    const X87_RC_AND_MASKS: u16 = 0x0C3F;
    /// Their model values: round to nearest, every exception masked.
    const X87_MODEL: u16 = 0x003F;

    /// MXCSR, and the x87 control word when the guard changed it (the model never does).
    pub struct Env {
        mxcsr: u32,
        x87: Option<u16>,
    }

    #[inline(always)]
    fn mxcsr() -> u32 {
        let mut v: u32 = 0;
        // SAFETY: stores MXCSR into a local.
        unsafe { asm!("stmxcsr [{}]", in(reg) &mut v, options(nostack, preserves_flags)) };
        v
    }

    #[inline(always)]
    fn set_mxcsr(v: u32) {
        // SAFETY: loads a valid MXCSR value (reserved bits 16-31 clear: callers pass values
        // read from the register or MODEL_MXCSR).
        unsafe { asm!("ldmxcsr [{}]", in(reg) &v, options(nostack, preserves_flags, readonly)) };
    }

    #[inline(always)]
    fn x87() -> u16 {
        let mut v: u16 = 0;
        // SAFETY: stores the x87 control word into a local.
        unsafe { asm!("fnstcw [{}]", in(reg) &mut v, options(nostack, preserves_flags)) };
        v
    }

    #[inline(always)]
    fn set_x87(v: u16) {
        // SAFETY: loads a control word read from the register, with some bits changed.
        unsafe { asm!("fldcw [{}]", in(reg) &v, options(nostack, preserves_flags, readonly)) };
    }

    #[inline(always)]
    pub fn enter() -> Env {
        let mxcsr = mxcsr();
        if mxcsr & MXCSR_CONTROL != MODEL_MXCSR {
            set_mxcsr(MODEL_MXCSR);
        }
        let cw = x87();
        let x87 = (cw & X87_RC_AND_MASKS != X87_MODEL).then(|| {
            set_x87((cw & !X87_RC_AND_MASKS) | X87_MODEL);
            cw
        });
        Env { mxcsr, x87 }
    }

    #[inline(always)]
    pub fn restore(env: &Env) {
        if mxcsr() != env.mxcsr {
            set_mxcsr(env.mxcsr);
        }
        if let Some(cw) = env.x87 {
            set_x87(cw);
        }
    }
}

#[cfg(target_arch = "aarch64")]
mod imp {
    use std::arch::asm;

    /// The FPCR bits the model needs clear: FIZ, AH, NEP (bits 0-2), the trap enables IOE, DZE,
    /// OFE, UFE, IXE (8-12) and IDE (15), FZ16 (19), RMode (22-23: round to nearest), FZ (24),
    /// DN (25).
    const FPCR_MODEL_CLEAR: u64 = 0x03C8_9F07;

    /// FPCR and FPSR.
    pub struct Env {
        fpcr: u64,
        fpsr: u64,
    }

    #[inline(always)]
    fn fpcr() -> u64 {
        let v: u64;
        // SAFETY: reads FPCR.
        unsafe { asm!("mrs {}, fpcr", out(reg) v, options(nomem, nostack, preserves_flags)) };
        v
    }

    #[inline(always)]
    fn set_fpcr(v: u64) {
        // SAFETY: writes FPCR with a value read from it, some bits cleared.
        unsafe { asm!("msr fpcr, {}", in(reg) v, options(nomem, nostack, preserves_flags)) };
    }

    #[inline(always)]
    fn fpsr() -> u64 {
        let v: u64;
        // SAFETY: reads FPSR.
        unsafe { asm!("mrs {}, fpsr", out(reg) v, options(nomem, nostack, preserves_flags)) };
        v
    }

    #[inline(always)]
    fn set_fpsr(v: u64) {
        // SAFETY: writes FPSR with a value read from it.
        unsafe { asm!("msr fpsr, {}", in(reg) v, options(nomem, nostack, preserves_flags)) };
    }

    #[inline(always)]
    pub fn enter() -> Env {
        let env = Env {
            fpcr: fpcr(),
            fpsr: fpsr(),
        };
        if env.fpcr & FPCR_MODEL_CLEAR != 0 {
            set_fpcr(env.fpcr & !FPCR_MODEL_CLEAR);
        }
        env
    }

    #[inline(always)]
    pub fn restore(env: &Env) {
        if fpcr() != env.fpcr {
            set_fpcr(env.fpcr);
        }
        if fpsr() != env.fpsr {
            set_fpsr(env.fpsr);
        }
    }
}

#[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
mod imp {
    /// Nothing saved on targets without a guard.
    pub struct Env;

    #[inline(always)]
    pub fn enter() -> Env {
        Env
    }

    #[inline(always)]
    pub fn restore(_: &Env) {}
}
