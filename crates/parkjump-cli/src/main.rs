//! The `parkjump` command line: a thin layer over the `parkjump` library.
//! Errors go to stderr with exit code 2.

/// This binary's `print!`: std's, except that a reader who has gone away
/// (`parkjump … | head`) ends the program quietly instead of a panic (see
/// [`output::write_stdout`]). Defined before the modules so it shadows std's
/// in all of them.
macro_rules! print {
    ($($arg:tt)*) => { $crate::output::write_stdout(format_args!($($arg)*)) };
}

/// This binary's `println!`: see [`print!`].
macro_rules! println {
    () => { $crate::output::write_stdout(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::output::write_stdout(format_args!("{}\n", format_args!($($arg)*))) };
}

mod cmd;
mod input;
mod limits;
mod output;
mod progress;
mod rider;
mod units;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use std::process::ExitCode;

/// Design snow-park jumps and check how safe they are: speeds on the snow,
/// flights, equivalent fall height (EFH), inversion risk.
///
/// Conventions: x horizontal (downhill), y up, SI units; pitches and angles in
/// degrees, positive for a descending slope (approach, landing) and for a
/// ramp rising to the lip (takeoff). Flight and landing coordinates have
/// their origin at the takeoff lip.
#[derive(Debug, Parser)]
#[command(name = "parkjump", version, allow_negative_numbers = true)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    #[command(flatten)]
    rider: rider::RiderArgs,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Speed down an approach: a straight slope or a measured profile (terminal speed, USTPC 80 % rule)
    Approach(cmd::approach::ApproachArgs),
    /// The standard approach–transition–takeoff: lip height (Table II), takeoff speed, accelerations
    Takeoff(cmd::takeoff::TakeoffArgs),
    /// One flight from the lip onto a tabletop or a measured landing: where, how hard (EFH), how long
    Fly(cmd::fly::FlyArgs),
    /// EFH of every landing on a surveyed jump (x,y or distance-angle; CSV or XLSX; m or ft)
    Analyze(cmd::analyze::AnalyzeArgs),
    /// A tabletop: EFH along it, the knuckle, the soft-landing region; sweeps; the approach-length study
    Tabletop(cmd::tabletop::TabletopCmdArgs),
    /// Inversion hazard of a curved takeoff: rotation in the air and total backward angle (Sec. IV)
    Inversion(cmd::inversion::InversionArgs),
    /// Design a constant-EFH jump on a slope: design speed, lip height, snow, build sheet (Sec. V)
    Design(cmd::design::DesignArgs),
    /// A constant-EFH jump and a tabletop on the same slope and design speed (Fig. 11)
    Compare(cmd::design::CompareArgs),
    /// A constant-EFH landing surface (Eq. 20): the same EFH at every takeoff speed
    EfhSurface(cmd::efh_surface::EfhSurfaceArgs),
    /// Every combination of rider, snow and air values on one jump: speeds, pops, drag, wind… (Sec. II.C)
    Sweep(cmd::sweep::SweepArgs),
    /// The whole parameter space of a jump against the criteria: pass fractions, worst cases, EFH maps,
    /// start points per snow condition (a designed jump, a tabletop, or a surveyed landing)
    Envelope(cmd::envelope::EnvelopeArgs),
    /// Reproduce the paper's tables and figures into a folder, with a report of agreement
    Reproduce(cmd::reproduce::ReproduceArgs),
    /// One self-contained HTML report (or its data with --json): inputs and provenance, criteria, figures,
    /// stations, assumptions, warnings; `report analyze FILE …` or `report design …` with those commands' flags
    #[command(subcommand)]
    Report(cmd::report::ReportCommand),
    /// The design and analysis workbench in a browser: a local web server with pages and a JSON API
    Serve(cmd::serve::ServeArgs),
}

impl Command {
    /// The running command as typed: its name and, for a command with its own
    /// subcommands, the one given (`["envelope", "design"]`).
    fn path(&self) -> Vec<&'static str> {
        use cmd::envelope::EnvelopeForm as E;
        use cmd::report::ReportCommand as R;
        let (name, sub) = match self {
            Command::Approach(_) => ("approach", None),
            Command::Takeoff(_) => ("takeoff", None),
            Command::Fly(_) => ("fly", None),
            Command::Analyze(_) => ("analyze", None),
            Command::Tabletop(_) => ("tabletop", None),
            Command::Inversion(_) => ("inversion", None),
            Command::Design(_) => ("design", None),
            Command::Compare(_) => ("compare", None),
            Command::EfhSurface(_) => ("efh-surface", None),
            Command::Sweep(_) => ("sweep", None),
            Command::Envelope(a) => match a.form {
                E::Design(_) => ("envelope", Some("design")),
                E::Tabletop(_) => ("envelope", Some("tabletop")),
                E::Profile(_) => ("envelope", Some("profile")),
            },
            Command::Reproduce(_) => ("reproduce", None),
            Command::Report(R::Analyze(_)) => ("report", Some("analyze")),
            Command::Report(R::Design(_)) => ("report", Some("design")),
            Command::Serve(_) => ("serve", None),
        };
        std::iter::once(name).chain(sub).collect()
    }
}

fn main() -> ExitCode {
    let cli = match parse_cli(std::env::args_os()) {
        Ok(c) => c,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() { ExitCode::from(2) } else { ExitCode::SUCCESS };
        }
    };
    match run(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}

/// Parses a command line with every flag's range applied (see [`limits`]):
/// what `main` and `parkjump serve` both use.
fn parse_cli<I, T>(argv: I) -> Result<Cli, clap::Error>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let mut command = limits::apply(Cli::command());
    command
        .try_get_matches_from_mut(argv)
        .and_then(|mut m| Cli::from_arg_matches_mut(&mut m))
        .map_err(|e| e.format(&mut command))
}

/// Runs the parsed command (also in-process, for `parkjump serve`).
fn run(cli: &Cli) -> anyhow::Result<()> {
    let (name, inputs): (&str, serde_json::Value) = match &cli.command {
        Command::Approach(a) => ("approach", serde_json::to_value(a).unwrap_or_default()),
        Command::Takeoff(a) => ("takeoff", serde_json::to_value(a).unwrap_or_default()),
        Command::Fly(a) => ("fly", serde_json::to_value(a).unwrap_or_default()),
        Command::Analyze(a) => ("analyze", serde_json::to_value(a).unwrap_or_default()),
        Command::Tabletop(a) => ("tabletop", serde_json::to_value(a).unwrap_or_default()),
        Command::Inversion(a) => ("inversion", serde_json::to_value(a).unwrap_or_default()),
        Command::Design(a) => ("design", serde_json::to_value(a).unwrap_or_default()),
        Command::Compare(a) => ("compare", serde_json::to_value(a).unwrap_or_default()),
        Command::EfhSurface(a) => ("efh-surface", serde_json::to_value(a).unwrap_or_default()),
        Command::Sweep(a) => ("sweep", serde_json::to_value(a).unwrap_or_default()),
        Command::Envelope(a) => ("envelope", serde_json::to_value(a).unwrap_or_default()),
        Command::Reproduce(a) => ("reproduce", serde_json::to_value(a).unwrap_or_default()),
        Command::Report(a) => ("report", serde_json::to_value(a).unwrap_or_default()),
        Command::Serve(a) => return cmd::serve::run(a),
    };
    // Every human output of this command in its --units (JSON stays SI).
    let _units = units::scoped(units::Display::of_inputs(&inputs)?);
    let mut run = output::Run::new(name, &inputs);
    run.inputs_from(&cli.rider);
    if let Ok(c) = cli.rider.conditions() {
        run.input("conditions", c);
    }
    let r = &mut run;
    match &cli.command {
        Command::Approach(a) => cmd::approach::run(a, &cli.rider, r),
        Command::Takeoff(a) => cmd::takeoff::run(a, &cli.rider, r),
        Command::Fly(a) => cmd::fly::run(a, &cli.rider, r),
        Command::Analyze(a) => cmd::analyze::run(a, &cli.rider, r),
        Command::Tabletop(a) => cmd::tabletop::run(a, &cli.rider, r),
        Command::Inversion(a) => cmd::inversion::run(a, &cli.rider, r),
        Command::Design(a) => cmd::design::run(a, &cli.rider, r),
        Command::Compare(a) => cmd::design::run_compare(a, &cli.rider, r),
        Command::EfhSurface(a) => cmd::efh_surface::run(a, &cli.rider, r),
        Command::Sweep(a) => cmd::sweep::run(a, &cli.rider, r),
        Command::Envelope(a) => cmd::envelope::run(a, &cli.rider, r),
        Command::Reproduce(a) => cmd::reproduce::run(a, &cli.rider, r),
        Command::Report(a) => cmd::report::run(a, &cli.rider, r),
        Command::Serve(a) => cmd::serve::run(a),
    }
    .map_err(|e| limits::name_the_flag(&Cli::command(), &cli.command.path(), e))
    .and_then(|()| run.finish())
}
