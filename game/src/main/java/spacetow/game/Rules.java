package spacetow.game;

import crappy.math.Vec2;
import java.util.List;

/**
 * SpaceTow's tuning: sizes, masses, forces and timings. Scale: the visible world is about 10 units
 * high ({@link Camera#VIEW_HEIGHT}), so the ship is about 0.5 units across; gravity is
 * (0, -0.95) units/s² (set by the level files). Masses follow from densities and areas.
 */
public final class Rules {
    private Rules() {
    }

    /** The ship: a triangle 0.5 wide and 0.5 tall, nose along local +y (its heading). */
    public static final List<Vec2> SHIP_VERTICES =
            List.of(new Vec2(0.0, 0.32), new Vec2(-0.25, -0.18), new Vec2(0.25, -0.18));
    /** Area 0.125, so mass 1.0. */
    public static final double SHIP_DENSITY = 8.0;
    /** Thrust force along the heading: lifts the ship alone at 4 - 0.95 = 3.05 units/s², and with the payload (2.51 mass units) at 0.64. */
    public static final double THRUST_FORCE = 4.0;
    /** Turning torque; the ship's moment of inertia about its centroid is about 0.024, so about 6 rad/s². */
    public static final double TURN_TORQUE = 0.15;

    /** The tow rope's ship end, in ship coordinates: the middle of its rear edge, 0.167 behind the centroid. */
    public static final Vec2 TOW_ANCHOR = new Vec2(0.0, -0.18);
    /** Largest distance from the tow anchor to the payload's centre at which space attaches the rope. */
    public static final double TOW_RANGE = 1.5;
    public static final double ROPE_STIFFNESS = 50000.0;
    public static final double ROPE_DAMPING = 100.0;
    public static final double ROPE_LIMIT = 150.0;
    public static final double ROPE_SAFE_PROPORTION = 0.75;

    /** The payload: a disc of radius 0.2 and mass about 1.51. */
    public static final double PAYLOAD_RADIUS = 0.2;
    public static final double PAYLOAD_DENSITY = 12.0;

    /** Material of the ship and payload. */
    public static final double BODY_FRICTION = 0.3;
    public static final double BODY_RESTITUTION = 0.2;

    /** Debris pieces spawned by one wreck, their half size, density and the spread of their speeds. */
    public static final int DEBRIS_PIECES = 6;
    public static final double DEBRIS_HALF_SIZE = 0.05;
    public static final double DEBRIS_DENSITY = 4.0;
    public static final double DEBRIS_SPEED = 1.5;
    public static final double DEBRIS_SPIN = 6.0;
    /** Debris appears within this distance of the wreck's centre. */
    public static final double DEBRIS_SCATTER = 0.15;

    /** Updates between the win and the level being complete (3 s at 50 updates/s) while physics carries on. */
    public static final int WIN_HOLD_UPDATES = 150;
}
