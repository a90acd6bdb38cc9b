package spacetow.game;

import crappy.math.Vec2;

/**
 * The view's centre, following a target smoothly: each update it moves a fixed fraction of the way
 * to the target (exponential smoothing, {@link #SMOOTHING} per update). Pure and deterministic, so
 * it lives in the game state and replays exactly.
 *
 * <p>A respawn moves the target far in one update, the moment a camera is most likely to produce
 * NaN or infinity. Here no non-finite value can get in: a non-finite target is replaced by the fallback point (the ship's
 * start), and should a step ever give a non-finite centre (a target near the limits of double
 * range) the camera snaps to the fallback; a non-finite fallback is replaced by the origin.
 */
public final class Camera {
    /** Fraction of the remaining distance covered per update: about 0.3 s half-life at 50 updates/s. */
    public static final double SMOOTHING = 0.05;
    /** Height of the visible world in world units; see docs/level-design.md for the scale. */
    public static final double VIEW_HEIGHT = 10.0;

    private Vec2 center;
    private CameraTarget target;

    /** A camera looking at {@code start} (or the origin if that is not finite), following the ship. */
    public Camera(Vec2 start) {
        this.center = start.isFinite() ? start : Vec2.ZERO;
        this.target = CameraTarget.SHIP;
    }

    /**
     * One update of smoothing. Reads the target kind and point and the fallback; writes the centre.
     *
     * @param kind     what is being followed (kept for the renderer and traces)
     * @param point    where it is; may be non-finite, then {@code fallback} is used
     * @param fallback where to look when nothing valid is known (the ship's start)
     */
    public void follow(CameraTarget kind, Vec2 point, Vec2 fallback) {
        Vec2 safeFallback = fallback != null && fallback.isFinite() ? fallback : Vec2.ZERO;
        Vec2 goal = point != null && point.isFinite() ? point : safeFallback;
        Vec2 next = center.plus(goal.minus(center).times(SMOOTHING));
        center = next.isFinite() ? next : safeFallback;
        target = kind;
    }

    /** Jumps straight to {@code point} (new level); a non-finite point jumps to the origin. */
    public void snapTo(Vec2 point, CameraTarget kind) {
        center = point.isFinite() ? point : Vec2.ZERO;
        target = kind;
    }

    public Vec2 center() {
        return center;
    }

    public CameraTarget target() {
        return target;
    }
}
