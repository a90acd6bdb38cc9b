package crappy.world;

/**
 * A value that became NaN or infinite inside an update: which update, which body (or connector),
 * which field and what it was. Users cannot put such values in (every setter and definition
 * rejects them), so one arising here comes from the simulation itself: a connector too stiff for
 * the sub-step (h·√(k/m) beyond the integrator's stability bound), a truncation rule returning
 * NaN, or an overflow. Thrown at the end of the update, before the state hash and the snapshot are
 * published, so a recorder reading the snapshot never sees the value; the world refuses further
 * updates until a captured state is restored (see docs/stability.md).
 */
public final class NonFiniteStateException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final long update;
    private final String owner;
    private final int id;
    private final String field;
    private final double value;

    NonFiniteStateException(long update, String owner, int id, String field, double value) {
        super("update " + update + ": " + owner + " " + id + " field " + field + " became " + value
                + " (expected a finite value)");
        this.update = update;
        this.owner = owner;
        this.id = id;
        this.field = field;
        this.value = value;
    }

    /** The 1-based number of the update that produced the value (the world's update count + 1). */
    public long update() {
        return update;
    }

    /** {@code "body"} or {@code "connector"}. */
    public String owner() {
        return owner;
    }

    /** Id of the body or connector. */
    public int id() {
        return id;
    }

    /**
     * The field, named as in {@link BodySnapshot} ({@code x}, {@code y} for the centre of mass here,
     * {@code angle}, {@code vx}, {@code vy}, {@code w}) or {@code length}, {@code tension} of a connector.
     */
    public String field() {
        return field;
    }

    public double value() {
        return value;
    }
}
