package crappy.dynamics;

/**
 * How a body takes part in the simulation: one of three kinds.
 *
 * <ul>
 *   <li>{@link #STATIC}: never moves and accepts no force, impulse or velocity at all.</li>
 *   <li>{@link #DYNAMIC}: moved by engine forces (gravity, connectors, contacts) and by forces the
 *       programmer applies.</li>
 *   <li>{@link #KINEMATIC}: ignores engine forces (gravity, connectors, contacts) but accepts the
 *       forces, impulses and velocities the programmer gives it; behaves as infinitely heavy in
 *       contacts.</li>
 * </ul>
 */
public enum BodyType {
    STATIC,
    DYNAMIC,
    KINEMATIC
}
