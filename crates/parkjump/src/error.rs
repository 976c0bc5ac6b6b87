//! One error type for the whole library.
//!
//! Every variant carries the offending value and, where there is one, the
//! limit it broke, so that a message can be shown to a park manager as it is.
//! Lengths are in metres, speeds in m/s and angles in degrees in the
//! *messages* (that is what people read); the fields say their unit.

use thiserror::Error;

/// Result alias used throughout the crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything that can go wrong in parkjump's physics.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum Error {
    /// A parameter is NaN or infinite.
    #[error("{field} must be a finite number, got {value}")]
    NotFinite {
        /// Name of the parameter, as the user knows it.
        field: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter is outside the range where the model means anything.
    #[error("{field} = {} is out of range: {limit}", crate::ranges::readable(*value))]
    OutOfRange {
        /// Name of the parameter, as the user knows it.
        field: &'static str,
        /// The value given.
        value: f64,
        /// The limit, in words (e.g. "must be > 0").
        limit: String,
    },
    /// A measured profile whose x goes backwards.
    #[error("profile row {row}: x = {x_m} m is less than the previous x = {previous_x_m} m (x must not decrease)")]
    XDecreasing {
        /// 1-based index of the offending point.
        row: usize,
        /// Its x, m.
        x_m: f64,
        /// The previous point's x, m.
        previous_x_m: f64,
    },
    /// A measured profile with too few distinct stations.
    #[error("a measured profile needs at least {needed} distinct x stations, got {got}")]
    TooFewPoints {
        /// Minimum number of distinct stations.
        needed: usize,
        /// Number given.
        got: usize,
    },
    /// A query outside a profile's extent.
    #[error("x = {x_m} m is outside the profile, which spans {start_m} m to {end_m} m")]
    OutsideProfile {
        /// The x asked for, m.
        x_m: f64,
        /// Start of the profile, m.
        start_m: f64,
        /// End of the profile, m.
        end_m: f64,
    },
    /// A profile piece that cannot be built (e.g. a surface turning vertical).
    #[error("invalid profile: {reason}")]
    InvalidProfile {
        /// Why.
        reason: String,
    },
    /// The rider came to rest on the snow before the end of the profile.
    /// The message leads with distances along the snow (from the start, and
    /// short of the end), which mean something whatever frame the profile's
    /// x is in; x follows in brackets.
    #[error("the rider stops {distance_m:.2} m along the surface from the start, {short_of_end_m:.2} m (along the surface) short of the end (at x = {x_m:.2} m; the end is at x = {end_x_m:.2} m); about {missing_speed_m_s:.2} m/s more speed at the start would be needed")]
    RiderStops {
        /// Where the rider stopped, m.
        x_m: f64,
        /// Arc length travelled, m.
        distance_m: f64,
        /// Arc length from where the rider stopped to the end, m.
        short_of_end_m: f64,
        /// The end of the profile, m.
        end_x_m: f64,
        /// Extra starting speed that would carry the rider to the end, m/s
        /// (an estimate from the energy still to be lost, see `slide`).
        missing_speed_m_s: f64,
    },
    /// The rider cannot start moving from rest: the slope is too shallow for
    /// the friction.
    #[error(
        "a rider at rest at x = {x_m:.2} m does not start to slide: slope {:.2}° is not steeper than the friction \
         angle {:.2}°",
        .pitch_rad.to_degrees(), .friction_angle_rad.to_degrees()
    )]
    CannotStart {
        /// Where, m.
        x_m: f64,
        /// Pitch of the surface there, rad (positive downhill).
        pitch_rad: f64,
        /// atan(μ), rad.
        friction_angle_rad: f64,
    },
    /// No landing within the flight-time limit.
    #[error(
        "no landing within the flight-time limit of {limit_s} s (the mass centre is then at x = {x_m:.2} m, \
         y = {y_m:.2} m)"
    )]
    NoLanding {
        /// The limit, s.
        limit_s: f64,
        /// Where the mass centre is at the limit, m.
        x_m: f64,
        /// Its height there, m (lip frame).
        y_m: f64,
    },
    /// The flight left the end of the landing profile without touching it.
    #[error("the rider flies past the end of the landing surface at x = {end_x_m:.2} m while still {height_above_m:.2} m above it")]
    FlewPastEnd {
        /// Where the surface ends, m.
        end_x_m: f64,
        /// Height of the path above the surface's end, m.
        height_above_m: f64,
    },
    /// The rider comes down short of a landing that starts past a gap: the
    /// mass centre meets the snow before the landing's first point (on the
    /// gap's face, the front of its edge, or back on the lip), so the rider
    /// strikes the step or falls into the gap instead of landing.
    #[error(
        "the rider comes down short of the landing, which starts past a gap or step at \
         x = {landing_start_x_m:.2} m: the mass centre meets the snow at x = {x_m:.2} m, y = {y_m:.2} m (the face or \
         edge, or the lip)"
    )]
    ShortOfGap {
        /// Where the mass centre meets the snow, m.
        x_m: f64,
        /// Its height there, m (lip frame).
        y_m: f64,
        /// The landing's first point, the edge over the gap, m.
        landing_start_x_m: f64,
    },
    /// The rider falls into the gap before a landing that starts past one:
    /// at the flight-time limit the mass centre is still in the air short of
    /// the landing's first point and below it, having touched nothing (a slow
    /// rider over a gap, which has no floor in the model).
    #[error(
        "the rider falls into the gap short of the landing, which starts at x = {landing_start_x_m:.2} m, \
         y = {landing_start_y_m:.2} m: {limit_s} s after takeoff the mass centre is at x = {x_m:.2} m, \
         y = {y_m:.2} m and has touched nothing"
    )]
    FallsIntoGap {
        /// Where the mass centre is at the flight-time limit, m.
        x_m: f64,
        /// Its height there, m (lip frame).
        y_m: f64,
        /// The landing's first point, the edge over the gap, m.
        landing_start_x_m: f64,
        /// Its height, m (lip frame).
        landing_start_y_m: f64,
        /// The flight-time limit, s.
        limit_s: f64,
    },
    /// A rider who never rises above the snow at the lip (a slow rider who
    /// drops off it or pushes down, [`Error::NeverAboveSnow`]) in front of a
    /// landing that starts past a gap: such a rider rolls off the lip into
    /// the gap or onto the step's face.
    #[error(
        "the rider never rises above the snow at the lip (a slow rider who drops off it or pushes down), and the \
         landing starts past a gap or step at x = {landing_start_x_m:.2} m, y = {landing_start_y_m:.2} m: such a rider \
         falls into the gap or strikes the step; a faster takeoff or less pop down clears it"
    )]
    RollsIntoGap {
        /// The landing's first point, the edge over the gap, m.
        landing_start_x_m: f64,
        /// Its height, m (lip frame).
        landing_start_y_m: f64,
    },
    /// A rider of this height would strike the edge of a landing that starts
    /// past the lip (a step-up) as they take off: their mass centre at the
    /// lip is already inside the surface round the step's edge and face.
    #[error(
        "a rider whose mass centre rides {rider_height_m:.2} m above the snow strikes the landing's edge at \
         x = {edge_x_m:.2} m, y = {edge_y_m:.2} m as they take off: at the lip the mass centre is {distance_m:.3} m \
         from the edge and already inside the surface it would meet (the step starts too close to the lip, or too \
         high, for such a rider)"
    )]
    StrikesEdgeAtTakeoff {
        /// The rider height, m.
        rider_height_m: f64,
        /// The landing's first point, m.
        edge_x_m: f64,
        /// Its height, m (lip frame).
        edge_y_m: f64,
        /// From the mass centre at the lip to the edge, m.
        distance_m: f64,
    },
    /// The rider is never seen above the snow before the end of the landing
    /// surface (a landing counts only after that): a slow rider who drops off
    /// the lip or pops down stays inside the surface the mass centre meets.
    #[error(
        "the rider never rises above the landing surface: at its end, x = {end_x_m:.2} m, the mass centre is \
         {depth_m:.2} m below it (a slow rider who drops off the lip or pushes down); a faster takeoff or less \
         pop down leaves the snow"
    )]
    NeverAboveSnow {
        /// Where the surface ends, m.
        end_x_m: f64,
        /// How far below the surface's end the path is there, m.
        depth_m: f64,
    },
    /// The rider is never seen above the snow before the flight-time limit:
    /// the mass centre is then below the landing surface, so it never left
    /// it (a flight above the snow lands as it comes down). A slow rider who
    /// drops off the lip or pushes down rolls over it; the model flies such a
    /// rider on under the snow, so no landing is counted.
    #[error(
        "the rider never rises above the landing surface: {limit_s} s after takeoff the mass centre is at \
         x = {x_m:.2} m, {depth_m:.2} m below it (a slow rider who drops off the lip or pushes down rolls over it, \
         which the flight model does not follow); a faster takeoff or less pop down leaves the snow"
    )]
    NeverLeavesSnow {
        /// The flight-time limit, s.
        limit_s: f64,
        /// Where the mass centre is at the limit, m.
        x_m: f64,
        /// Its height there, m (lip frame).
        y_m: f64,
        /// How far below the surface it is there, m.
        depth_m: f64,
    },
    /// The path goes into the surface as it leaves the lip, where the surface
    /// rises above the takeoff line (the ramp's direction at the lip): the
    /// surface past the lip rises steeper than the takeoff, a wall or step
    /// the rider strikes. Found at the first look after takeoff (before the
    /// rider has been above the snow) that finds the path below the surface
    /// there; the path went in between the lip and that look. Without this a
    /// path flown on under the surface would come out past the rise and
    /// "land" behind it.
    #[error(
        "the rider's path goes into the surface as it leaves the lip: at x = {x_m:.3} m (lip frame) the mass centre \
         is {depth_m:.3} m below it, and the surface there is {above_takeoff_line_m:.3} m above the takeoff line \
         (the ramp's direction at the lip): past the lip it rises steeper than the takeoff, and the rider strikes \
         it instead of flying"
    )]
    StrikesRisingSurface {
        /// Where the path is found below the surface, m (lip frame).
        x_m: f64,
        /// The path's height there, m (lip frame).
        y_m: f64,
        /// How far below the surface it is there, m.
        depth_m: f64,
        /// How far the surface there is above the takeoff line through the
        /// launch point, m.
        above_takeoff_line_m: f64,
    },
    /// The flight starts below the landing surface.
    #[error("the flight starts {depth_m:.3} m below the landing surface at x = {x_m:.2} m")]
    StartsBelowSurface {
        /// Where, m.
        x_m: f64,
        /// How far below, m.
        depth_m: f64,
    },
    /// The design rider leaves the snow on the approach, before the lip, so
    /// the lip speed (the design speed) depends on how they land again.
    #[error(
        "the design rider leaves the snow at x = {x_m:.2} m, {before_lip_m:.2} m before the lip, at {speed_m_s:.2} m/s \
         (a crest of the approach taken fast): the design speed would depend on how they land again; smooth the \
         approach there, start lower, or give the design speed"
    )]
    LeavesSnowBeforeLip {
        /// Where the rider leaves the snow, ground-frame x, m.
        x_m: f64,
        /// How far before the lip, horizontally, m.
        before_lip_m: f64,
        /// Speed there, m/s.
        speed_m_s: f64,
    },
    /// A rider sliding down an envelope's run-up stops before the lip: where,
    /// in the reader's terms (along the snow from their start, before the
    /// lip, which part of the run-up), not in the frame of the longest
    /// approach modelled.
    #[error(
        "the rider stops {from_start_m:.2} m along the snow from their start, {before_lip_m:.2} m (along the \
         surface) before the lip, {part}; about {missing_speed_m_s:.2} m/s more speed at the start would be needed"
    )]
    StopsBeforeLip {
        /// Arc length from the rider's start to where they stop, m.
        from_start_m: f64,
        /// Arc length from where they stop to the lip, m.
        before_lip_m: f64,
        /// Which part of the run-up they stop on.
        part: crate::envelope::jump::RunUpPart,
        /// Extra starting speed that would carry them to the lip, m/s.
        missing_speed_m_s: f64,
    },
    /// A rider sliding down an envelope's run-up leaves the snow before the
    /// lip (where the normal force vanishes: a convex crest taken fast), so
    /// they do not take off from the lip.
    #[error(
        "the rider leaves the snow {before_lip_m:.2} m (horizontally) before the lip, {from_start_m:.2} m along \
         the snow from their start, {part}, at {speed_m_s:.2} m/s: they do not take off from the lip"
    )]
    LeavesSnowOnRunUp {
        /// Horizontal distance from where they leave the snow to the lip, m.
        before_lip_m: f64,
        /// Arc length from their start to where they leave the snow, m.
        from_start_m: f64,
        /// Which part of the run-up they leave it on.
        part: crate::envelope::jump::RunUpPart,
        /// Speed there, m/s.
        speed_m_s: f64,
    },
    /// An integration needed more steps than allowed.
    #[error(
        "integration did not finish within {max_steps} steps (at t = {at}); tighten the input or raise the step limit"
    )]
    StepLimit {
        /// The limit.
        max_steps: usize,
        /// Independent variable reached.
        at: f64,
    },
    /// The integrator's step shrank to rounding level without meeting the
    /// tolerance (a singular or discontinuous right-hand side); not a step
    /// count, see [`Error::StepLimit`].
    #[error(
        "integration stalled at t = {at}: the step shrank to {step:.1e} without meeting the tolerance (the equations \
         are singular or jump there); check the input near that point or loosen the tolerance"
    )]
    StepSizeUnderflow {
        /// The step that was too small.
        step: f64,
        /// Independent variable reached.
        at: f64,
    },
    /// The takeoff does not rise relative to the approach.
    #[error(
        "the takeoff angle {:.2}° does not rise relative to the approach pitch {:.2}°: the takeoff must rise; \
         give a takeoff angle above {:.2}°",
        .takeoff_angle_rad.to_degrees(), .approach_pitch_rad.to_degrees(), (-.approach_pitch_rad).to_degrees()
    )]
    TakeoffBelowSlope {
        /// θ_T, rad (positive rising).
        takeoff_angle_rad: f64,
        /// The approach pitch, rad (positive descending).
        approach_pitch_rad: f64,
    },
    /// The design EFH is not below the lip's height above the ground.
    #[error(
        "EFH h = {efh_m} m is too large for the slope: the lip stands only {lip_height_m:.2} m above the ground, and \
         the constant-EFH surface starts near h below the lip; lower h below {lip_height_m:.2} m"
    )]
    EfhTooLargeForLip {
        /// h, m.
        efh_m: f64,
        /// The lip's height above the ground below it, m.
        lip_height_m: f64,
    },
    /// The designed landing would dip below the ground (a cut).
    #[error(
        "EFH h = {efh_m} m is too large for the slope at a {:.1}° takeoff: the landing would lie {depth_m:.2} m below \
         the ground at x = {x_from_lip_m:.2} m from the lip (the lip stands {lip_height_m:.2} m above the ground); \
         lower h, or raise the takeoff angle or the lip",
        .takeoff_angle_rad.to_degrees()
    )]
    LandingBelowGround {
        /// h, m.
        efh_m: f64,
        /// θ_T, rad.
        takeoff_angle_rad: f64,
        /// How far below the ground, m.
        depth_m: f64,
        /// Where, from the lip, m.
        x_from_lip_m: f64,
        /// The lip's height above the ground, m.
        lip_height_m: f64,
    },
    /// No landing up to a point leaves room for the bucket.
    #[error(
        "the bucket does not fit after any landing between the lip and x = {up_to_x_from_lip_m:.2} m: the design EFH \
         h = {efh_m} m puts the landing too close to the ground below the lip at {design_speed_m_s:.2} m/s; lower h, \
         lower the takeoff angle or raise the landing transition's g limit (now {max_normal_g} g)"
    )]
    BucketDoesNotFit {
        /// The farthest landing tried, from the lip, m.
        up_to_x_from_lip_m: f64,
        /// h, m.
        efh_m: f64,
        /// Design speed, m/s.
        design_speed_m_s: f64,
        /// The bucket's N/(mg) limit.
        max_normal_g: f64,
    },
    /// The landing is not steeper than the ground it should turn onto.
    #[error(
        "the landing at x = {x_from_lip_m:.2} m from the lip descends at {:.2}°, no steeper than the parent ({:.2}°): \
         it would need a convex roll-over, not a bucket; use a steeper h or takeoff angle",
        .landing_pitch_rad.to_degrees(), .ground_pitch_rad.to_degrees()
    )]
    LandingNotSteeperThanGround {
        /// Where, from the lip, m.
        x_from_lip_m: f64,
        /// The landing's pitch there, rad (positive descending).
        landing_pitch_rad: f64,
        /// The ground's pitch, rad (positive descending).
        ground_pitch_rad: f64,
    },
    /// The bucket cannot be joined tangentially to a curved terrain.
    #[error(
        "the landing transition cannot be joined tangentially to the terrain near x = {near_x_from_lip_m:.2} m from \
         the lip (the terrain curves too much there for a {radius_m:.1} m bucket radius); smooth the terrain there or \
         change the landing transition's g limit"
    )]
    BucketCannotJoinTerrain {
        /// Where, from the lip, m.
        near_x_from_lip_m: f64,
        /// The bucket radius, m.
        radius_m: f64,
    },
    /// The design path never gets fast enough for the design EFH.
    #[error(
        "no constant-EFH landing holds h = {efh_m} m on the design path at {design_speed_m_s:.2} m/s before it meets \
         the ground {ground_x_from_lip_m:.2} m from the lip: the rider never falls far enough for that EFH; lower h or \
         raise the design speed"
    )]
    DesignPathTooSlowForEfh {
        /// h, m.
        efh_m: f64,
        /// Design speed, m/s.
        design_speed_m_s: f64,
        /// Where the design path meets the ground, from the lip, m.
        ground_x_from_lip_m: f64,
    },
    /// Every member on the design path is steeper than the buildable pitch.
    #[error(
        "every constant-EFH landing on the design path between {from_x_m:.2} m and {to_x_m:.2} m from the lip is \
         steeper than the buildable pitch {:.1}°: raise the buildable pitch or lower the takeoff angle",
        .buildable_pitch_rad.to_degrees()
    )]
    MembersSteeperThanBuildable {
        /// Nearest landing tried, from the lip, m.
        from_x_m: f64,
        /// Farthest, m.
        to_x_m: f64,
        /// The buildable pitch, rad.
        buildable_pitch_rad: f64,
    },
    /// The jump does not fit the space box at any takeoff angle tried.
    #[error(
        "even at a takeoff angle of {:.1}° {}: enlarge the space box by that much, or shorten the approach (now \
         {approach_length_m} m) to lower the design speed ({design_speed_m_s:.2} m/s)",
        .takeoff_angle_rad.to_degrees(),
        space_box_shortfall(*.needed_x_m, *.max_x_m, *.snow_depth_m, *.max_snow_depth_m)
    )]
    SpaceBoxNotMet {
        /// The lowest takeoff angle tried, rad.
        takeoff_angle_rad: f64,
        /// Where the landing rejoins the ground there, from the lip, m.
        needed_x_m: f64,
        /// The space box's limit, from the lip, m.
        max_x_m: f64,
        /// The deepest snow there, m.
        snow_depth_m: f64,
        /// The space box's depth limit, m.
        max_snow_depth_m: Option<f64>,
        /// Approach length, m.
        approach_length_m: f64,
        /// Design speed, m/s.
        design_speed_m_s: f64,
    },
    /// Lowering the takeoff angle to fit the space box made the design fail.
    #[error(
        "at a takeoff angle of {:.1}° the landing needs x up to {needed_x_m:.2} m from the lip against the space box's \
         x limit of {max_x_m} m (snow depth {snow_depth_m:.2} m); lowering the takeoff angle to {:.1}° does not help \
         ({cause}): enlarge the space box or shorten the approach (now {approach_length_m} m)",
        .takeoff_angle_rad.to_degrees(), .lowered_to_rad.to_degrees()
    )]
    SpaceBoxLoweringFails {
        /// The last takeoff angle that designed, rad.
        takeoff_angle_rad: f64,
        /// Where its landing rejoins the ground, from the lip, m.
        needed_x_m: f64,
        /// The space box's limit, m.
        max_x_m: f64,
        /// Its deepest snow, m.
        snow_depth_m: f64,
        /// The next, lower angle tried, rad.
        lowered_to_rad: f64,
        /// Why that one failed.
        cause: Box<Error>,
        /// Approach length, m.
        approach_length_m: f64,
    },
    /// A comparison tabletop that does not fit the design's slope.
    #[error(
        "a tabletop with H = {lip_height_m} m and D = {deck_m} m does not fit: the design path meets the ground at \
         {ground_x_from_lip_m:.2} m from the lip, and the deck must lie above the ground; shorten the deck or lower H"
    )]
    TabletopDoesNotFit {
        /// H, m.
        lip_height_m: f64,
        /// D, m.
        deck_m: f64,
        /// Where the design path meets the ground, from the lip, m.
        ground_x_from_lip_m: f64,
    },
    /// A constant-EFH surface's boundary point on or above the ramp line.
    #[error(
        "the boundary point ({x_m} m, {y_m} m) is not below the line of the ramp (y = x tan θ_T = {ramp_y_m:.3} m at \
         θ_T = {:.2}°): no jump without pop reaches it, with or without drag; lower the point",
        .takeoff_angle_rad.to_degrees()
    )]
    BoundaryAboveRampLine {
        /// x_F, m.
        x_m: f64,
        /// y_F, m.
        y_m: f64,
        /// The ramp line's height there, m.
        ramp_y_m: f64,
        /// θ_T, rad.
        takeoff_angle_rad: f64,
    },
    /// The design EFH cannot be met at a constant-EFH surface's boundary
    /// point: the landing there has too little energy height to give.
    #[error(
        "EFH h = {efh_m} m is too large for the boundary point ({x_m} m, {y_m} m): a landing there arrives with an \
         energy height v²/2g of only {energy_height_m:.4} m, and h must be less than that (the point is at or past \
         the edge of the constant-EFH region); lower h, or move the boundary point lower or farther out"
    )]
    EfhTooLargeAtBoundary {
        /// h at the boundary point, m.
        efh_m: f64,
        /// x_F, m.
        x_m: f64,
        /// y_F, m.
        y_m: f64,
        /// v_J²/2g of the landing there (Eq. 13's E(x, y) without drag), m.
        energy_height_m: f64,
    },
    /// A constant-EFH surface would already be vertical at its boundary point.
    #[error(
        "the constant-EFH surface through ({x_m} m, {y_m} m) with h = {efh_m} m would be vertical there (tangent \
         angle {:.4}°, at least 90°); lower h or the boundary point",
        .tangent_angle_rad.to_degrees()
    )]
    SurfaceVerticalAtBoundary {
        /// x_F, m.
        x_m: f64,
        /// y_F, m.
        y_m: f64,
        /// h there, m.
        efh_m: f64,
        /// The tangent argument of the surface equation there, rad.
        tangent_angle_rad: f64,
    },
    /// No takeoff within the speed limit flies (with drag) through a point.
    #[error(
        "the point ({x_m} m, {y_m} m) cannot be reached with drag by a takeoff of at most {max_takeoff_speed_m_s} \
         m/s (at that speed the path passes {short_by_m:.3} m below it): lower the point or raise the takeoff-speed \
         limit"
    )]
    PointOutOfReach {
        /// The point, m from the lip.
        x_m: f64,
        /// Its height, m.
        y_m: f64,
        /// The fastest takeoff tried, m/s.
        max_takeoff_speed_m_s: f64,
        /// How far below the point that takeoff's path passes, m.
        short_by_m: f64,
    },
    /// Every path from the lip, even the slowest takeoff's, passes below a point.
    #[error(
        "the point ({x_m} m, {y_m} m) is above the path of even the slowest takeoff ({min_takeoff_speed_m_s:.3e} m/s): \
         no jump from the lip passes through it; lower the point"
    )]
    PointAboveSlowestPath {
        /// The point, m from the lip.
        x_m: f64,
        /// Its height, m.
        y_m: f64,
        /// The slowest takeoff tried, m/s.
        min_takeoff_speed_m_s: f64,
    },
    /// A shooting for the takeoff speed through a point used up its trial flights.
    #[error(
        "no takeoff speed found whose path passes through ({x_m} m, {y_m} m) within {trials} trial flights (the \
         closest passed {miss_m:.3e} m from it; the last was at {takeoff_speed_m_s:.6} m/s): raise the trial-flight \
         limit or loosen the shooting tolerance"
    )]
    ShootingDidNotConverge {
        /// The point, m from the lip.
        x_m: f64,
        /// Its height, m.
        y_m: f64,
        /// Trial flights flown.
        trials: usize,
        /// The last takeoff speed tried, m/s.
        takeoff_speed_m_s: f64,
        /// The smallest miss, m (NaN if no trial gave one).
        miss_m: f64,
    },
    /// The path height at a point jumps across it as the takeoff speed changes.
    #[error(
        "the path height at x = {x_m} m jumps across y = {y_m} m near a takeoff of {takeoff_speed_m_s:.9} m/s (the \
         closest path missed by {miss_m:.3e} m): no takeoff speed passes smoothly through the point; move the point"
    )]
    PathJumpsAcrossPoint {
        /// The point, m from the lip.
        x_m: f64,
        /// Its height, m.
        y_m: f64,
        /// Where the jump is, m/s.
        takeoff_speed_m_s: f64,
        /// The smallest miss, m.
        miss_m: f64,
    },
    /// The landing surface lies above the lip at x = 0 by more than allowed.
    #[error(
        "the landing surface at the lip (x = 0) is at y = {surface_y_m:.3} m, above the lip by more than \
         {tolerance_m} m; the rider would start inside the snow: lower the landing near the lip, or start it \
         downhill of the lip"
    )]
    LipInsideLandingSurface {
        /// The surface's height at x = 0, m (NaN if it has none there).
        surface_y_m: f64,
        /// How far above the lip it may lie, m.
        tolerance_m: f64,
    },
    /// Approach lengths swept for a jump that has none (its takeoff speeds are given).
    #[error(
        "approach lengths were given, but this jump has no approach (its takeoff speeds are given): give takeoff \
         speeds or a jump with an approach, not both"
    )]
    ApproachLengthsWithoutApproach,
    /// A design search given approach lengths to sweep.
    #[error("a design search starts every rider at the top of each candidate's approach: give no approach lengths")]
    ApproachLengthsInDesignSearch,
    /// A design search given circular radii for a clothoid transition.
    #[error(
        "a clothoid transition is sized by its g limit: search circular radii with a circular transition, \
         or give no radii"
    )]
    RadiiWithClothoidTransition,
    /// An envelope map whose axes are the same parameter or one the jump's space does not sweep.
    #[error("cannot map {x} against {y}: each map needs two different parameters of this jump's space")]
    MapNeedsTwoParameters {
        /// The map's x parameter, by name.
        x: &'static str,
        /// Its y parameter.
        y: &'static str,
    },
    /// An envelope map over a parameter the space holds at one value: its
    /// cells would be one column, one row or one cell, which reads as a map
    /// but shows nothing of that parameter.
    #[error(
        "cannot map {x} against {y}: {} one value in this space, so the map would have one {}",
        fixed_axes(x, y, *x_value, *y_value),
        if x_value.is_some() && y_value.is_some() { "cell" } else if x_value.is_some() { "column" } else { "row" }
    )]
    MapAxisFixed {
        /// Which map, as a 0-based index into the maps asked for.
        map: usize,
        /// The map's x parameter, by name.
        x: &'static str,
        /// Its y parameter.
        y: &'static str,
        /// The x parameter's one value, if it has only one.
        x_value: Option<f64>,
        /// The y parameter's one value, if it has only one.
        y_value: Option<f64>,
    },
    /// A search that scanned its whole interval without a solution.
    #[error("no {what} between {low:.4} and {high:.4} {unit} {goal}")]
    NoSolutionInBracket {
        /// What was searched for, in the user's words (e.g. "approach length").
        what: &'static str,
        /// The input the search varies (a spec field, for the CLI to map to its flag).
        field: &'static str,
        /// Low end searched.
        low: f64,
        /// High end searched.
        high: f64,
        /// Unit of `low` and `high`.
        unit: &'static str,
        /// What it should achieve, with the numbers (e.g. "puts the start 20 m above the lip").
        goal: String,
    },
    /// A root or shooting solve that found no answer.
    #[error("{what}: {reason}")]
    NoSolution {
        /// What was being solved for.
        what: &'static str,
        /// Why it failed, with the numbers.
        reason: String,
    },
    /// A sampled search met a value that is not a number (a failed
    /// evaluation inside a sample, e.g. a state outside its profile): never
    /// skipped, since the answer might be hiding behind it.
    #[error("{what} could not be computed: it is not a number at {} {unit}", crate::ranges::readable(*.at))]
    NotANumberInside {
        /// What was being searched for, in the user's words ("the peak radial acceleration").
        what: &'static str,
        /// Where the value was not a number, in the search variable.
        at: f64,
        /// The search variable's unit and meaning ("s into the flight", "m from the lip").
        unit: &'static str,
    },
}

/// The space-box shortfall in words: by how much x and/or depth are over.
fn space_box_shortfall(needed_x_m: f64, max_x_m: f64, snow_depth_m: f64, max_snow_depth_m: Option<f64>) -> String {
    let mut what = Vec::new();
    let over_x = needed_x_m - max_x_m;
    if over_x > 0.0 {
        what.push(format!(
            "the landing needs x up to {needed_x_m:.2} m from the lip, {over_x:.2} m more than the space box's \
             x limit of {max_x_m} m"
        ));
    }
    if let Some((limit, over)) = max_snow_depth_m.map(|m| (m, snow_depth_m - m)).filter(|&(_, o)| o > 0.0) {
        what.push(format!(
            "the snow is {snow_depth_m:.2} m deep, {over:.2} m more than the space box's snow-depth limit of \
             {limit} m"
        ));
    }
    what.join(" and ")
}

impl Error {
    /// `self`, with a flight that reached the end of the landing surface
    /// below it ([`Error::FlewPastEnd`] with a negative height) told as what
    /// it is, [`Error::NeverAboveSnow`]: a flight that was ever above the
    /// snow lands on its way down, so such a rider never left it.
    pub fn never_above_snow_if_below(self) -> Self {
        match self {
            Self::FlewPastEnd { end_x_m, height_above_m } if height_above_m < 0.0 => {
                Self::NeverAboveSnow { end_x_m, depth_m: -height_above_m }
            }
            e => e,
        }
    }
    /// The input an error is about, as a spec field name (`efh_m`,
    /// `takeoff_deg`, `space_box.max_x_m`, …), for front ends that name their
    /// own flags; `None` when the error is not about one input.
    pub fn field(&self) -> Option<&'static str> {
        Some(match self {
            Self::NotFinite { field, .. } | Self::OutOfRange { field, .. } => field,
            Self::NoSolutionInBracket { field, .. } => field,
            Self::TakeoffBelowSlope { .. } | Self::MembersSteeperThanBuildable { .. } => "takeoff_deg",
            Self::EfhTooLargeForLip { .. }
            | Self::LandingBelowGround { .. }
            | Self::DesignPathTooSlowForEfh { .. }
            | Self::EfhTooLargeAtBoundary { .. } => "efh_m",
            Self::BucketDoesNotFit { .. } | Self::BucketCannotJoinTerrain { .. } => "landing_transition_max_normal_g",
            // Only the depth over its limit: the depth is the input to change.
            Self::SpaceBoxNotMet { needed_x_m, max_x_m, snow_depth_m, max_snow_depth_m: Some(d), .. }
                if needed_x_m <= max_x_m && snow_depth_m > d =>
            {
                "space_box.max_snow_depth_m"
            }
            Self::SpaceBoxNotMet { .. } | Self::SpaceBoxLoweringFails { .. } => "space_box.max_x_m",
            Self::LeavesSnowBeforeLip { .. } => "design_speed_override_m_s",
            _ => return None,
        })
    }
}

/// "x has" / "y has" / "x and y each have", with the values, for [`Error::MapAxisFixed`].
fn fixed_axes(x: &str, y: &str, x_value: Option<f64>, y_value: Option<f64>) -> String {
    let r = crate::ranges::readable;
    match (x_value, y_value) {
        (Some(a), Some(b)) => format!("{x} ({}) and {y} ({}) each have", r(a), r(b)),
        (Some(a), None) => format!("{x} ({}) has", r(a)),
        (None, Some(b)) => format!("{y} ({}) has", r(b)),
        (None, None) => "neither axis has".into(),
    }
}

/// Checks that `value` is finite, naming `field` otherwise.
pub(crate) fn finite(field: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(Error::NotFinite { field, value })
    }
}

/// Checks `value > 0` (and finite).
pub(crate) fn positive(field: &'static str, value: f64) -> Result<f64> {
    finite(field, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(Error::OutOfRange { field, value, limit: "must be > 0".into() })
    }
}

/// Checks `value >= 0` (and finite).
pub(crate) fn non_negative(field: &'static str, value: f64) -> Result<f64> {
    finite(field, value)?;
    if value >= 0.0 {
        Ok(value)
    } else {
        Err(Error::OutOfRange { field, value, limit: "must be >= 0".into() })
    }
}

/// Checks `lo <= value <= hi` (and finite); the limit text gives units.
pub(crate) fn within(field: &'static str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<f64> {
    finite(field, value)?;
    if (lo..=hi).contains(&value) {
        Ok(value)
    } else {
        Err(Error::OutOfRange { field, value, limit: format!("must be between {lo} and {hi}{unit}") })
    }
}
