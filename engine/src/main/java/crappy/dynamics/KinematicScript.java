package crappy.dynamics;

import java.util.Arrays;
import java.util.List;

/**
 * The scripted motion of a kinematic body over simulated (world) time: a chain of segments of
 * constant velocity, given either as velocities held for durations ({@link #ofVelocities}) or as
 * waypoints reached at times ({@link #ofWaypoints}), starting at t = 0 from a start pose. After the
 * last segment the body rests at the final pose.
 *
 * <p>In segment k, which starts at time t_k from pose p_k with velocity v_k, the pose at t is
 * exactly p_k + v_k·(t − t_k): the world sets it after every iteration, so the body follows its
 * script to the bit whatever the step, and never accumulates integration rounding. Waypoint
 * segments start at the waypoints themselves, so the body is exactly on a waypoint at its time.
 * The pose is the body's origin and angle; the velocities are those of the origin.
 */
public final class KinematicScript {
    /** One velocity segment: the origin's velocity and the angular velocity, held for {@code duration} seconds. */
    public record Segment(double duration, double vx, double vy, double angularVelocity) {
        public Segment {
            Checks.positive("script segment duration", duration);
            Checks.finite("script segment vx", vx);
            Checks.finite("script segment vy", vy);
            Checks.finite("script segment angularVelocity", angularVelocity);
        }
    }

    /** One waypoint: the origin's position and the angle reached at simulated time {@code time}. */
    public record Waypoint(double time, double x, double y, double angle) {
        public Waypoint {
            Checks.positive("script waypoint time", time);
            Checks.finite("script waypoint x", x);
            Checks.finite("script waypoint y", y);
            Checks.finite("script waypoint angle", angle);
        }
    }

    /** Start time of each segment, increasing; index n is the end of the last. */
    private final double[] start;
    /** Pose at the start of each segment; index n is the final pose. */
    private final double[] x;
    private final double[] y;
    private final double[] angle;
    private final double[] vx;
    private final double[] vy;
    private final double[] w;

    private KinematicScript(int n) {
        start = new double[n + 1];
        x = new double[n + 1];
        y = new double[n + 1];
        angle = new double[n + 1];
        vx = new double[n + 1];
        vy = new double[n + 1];
        w = new double[n + 1];
    }

    /** From pose (x0, y0, a0) at t = 0, each segment's velocities for its duration in turn. */
    public static KinematicScript ofVelocities(double x0, double y0, double a0, List<Segment> segments) {
        int n = requireSegments(segments.size());
        KinematicScript s = new KinematicScript(n);
        s.setStart(0, 0.0, x0, y0, a0);
        for (int k = 0; k < n; k++) {
            Segment seg = segments.get(k);
            s.vx[k] = seg.vx();
            s.vy[k] = seg.vy();
            s.w[k] = seg.angularVelocity();
            s.setStart(k + 1, s.start[k] + seg.duration(), s.x[k] + seg.vx() * seg.duration(),
                    s.y[k] + seg.vy() * seg.duration(), s.angle[k] + seg.angularVelocity() * seg.duration());
        }
        return s;
    }

    /** From pose (x0, y0, a0) at t = 0 through each waypoint at its time; times must increase. */
    public static KinematicScript ofWaypoints(double x0, double y0, double a0, List<Waypoint> waypoints) {
        int n = requireSegments(waypoints.size());
        KinematicScript s = new KinematicScript(n);
        s.setStart(0, 0.0, x0, y0, a0);
        for (int k = 0; k < n; k++) {
            Waypoint p = waypoints.get(k);
            if (!(p.time() > s.start[k])) {
                throw new IllegalArgumentException("script waypoint " + k + " time must be after " + s.start[k]
                        + " but was " + p.time());
            }
            double dt = p.time() - s.start[k];
            s.vx[k] = (p.x() - s.x[k]) / dt;
            s.vy[k] = (p.y() - s.y[k]) / dt;
            s.w[k] = (p.angle() - s.angle[k]) / dt;
            s.setStart(k + 1, p.time(), p.x(), p.y(), p.angle());
        }
        return s;
    }

    private static int requireSegments(int n) {
        if (n == 0) {
            throw new IllegalArgumentException("a script needs at least one segment or waypoint but had none");
        }
        return n;
    }

    private void setStart(int k, double t, double px, double py, double a) {
        start[k] = Checks.finite("script time", t);
        x[k] = Checks.finite("script x", px);
        y[k] = Checks.finite("script y", py);
        angle[k] = Checks.finite("script angle", a);
    }

    /** Number of segments. */
    public int segments() {
        return start.length - 1;
    }

    /** The segment in effect at {@code t}: the last whose start is at or before t; {@link #segments()} once the script has ended. */
    public int segmentAt(double t) {
        int k = Arrays.binarySearch(start, t);
        if (k >= 0) {
            return k;
        }
        return Math.max(0, -k - 2);
    }

    /** Origin x at {@code t} in segment {@code k} (from {@link #segmentAt}). */
    public double x(int k, double t) {
        return k == segments() ? x[k] : x[k] + vx[k] * (t - start[k]);
    }

    public double y(int k, double t) {
        return k == segments() ? y[k] : y[k] + vy[k] * (t - start[k]);
    }

    public double angle(int k, double t) {
        return k == segments() ? angle[k] : angle[k] + w[k] * (t - start[k]);
    }

    /** The origin's velocity in segment {@code k}; 0 after the end. */
    public double velocityX(int k) {
        return vx[k];
    }

    public double velocityY(int k) {
        return vy[k];
    }

    public double angularVelocity(int k) {
        return w[k];
    }

    /** When the last segment ends. */
    public double endTime() {
        return start[segments()];
    }
}
