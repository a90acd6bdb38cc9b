package spacetow.level;

/**
 * How crash debris leaves a level's world, so that long play stays as cheap as short play. A piece
 * leaves when it has been in the world {@code lifetime} simulated seconds (counted in whole
 * updates: at the start of the first update at least that long after the one that spawned it), and
 * at most {@code maxPieces} pieces take part in an update: beyond that the oldest (lowest engine
 * ids, which are given out in creation order) leave at the start of the update. Without either, a
 * long session with many crashes fills the world and every update gets slower.
 *
 * @param maxPieces the most debris pieces in the world during an update, 0 for none at all
 * @param lifetime simulated seconds a piece stays, > 0
 */
public record DebrisDef(int maxPieces, double lifetime) {
    /** Five wrecks of six pieces: more than any golden ever holds (so every golden is unchanged), and few enough that a pile of debris costs the update little. */
    public static final int DEFAULT_MAX_PIECES = 30;
    /** Above this, a level would keep so much debris that the bound no longer protects long play. */
    public static final int LARGEST_MAX_PIECES = 10_000;
    /**
     * Three simulated minutes: longer than any golden runs (the longest, level 3 complete, is 128 s),
     * so no stored golden changes, while the bound on pieces keeps long play cheap meanwhile.
     */
    public static final double DEFAULT_LIFETIME = 180.0;
    /** A day of play: a longer lifetime would mean "forever", which the piece bound already gives. */
    public static final double LONGEST_LIFETIME = 86_400.0;
    public static final DebrisDef DEFAULT = new DebrisDef(DEFAULT_MAX_PIECES, DEFAULT_LIFETIME);

    public DebrisDef {
        if (maxPieces < 0 || maxPieces > LARGEST_MAX_PIECES) {
            throw new IllegalArgumentException("maxPieces must be from 0 to " + LARGEST_MAX_PIECES + " but was " + maxPieces);
        }
        if (!(lifetime > 0.0 && lifetime <= LONGEST_LIFETIME)) {
            throw new IllegalArgumentException("lifetime must be > 0 and at most " + LONGEST_LIFETIME + " s but was "
                    + lifetime);
        }
    }

    /** The default lifetime with at most {@code maxPieces} pieces. */
    public DebrisDef(int maxPieces) {
        this(maxPieces, DEFAULT_LIFETIME);
    }

    /**
     * Whole updates of {@code deltaT} seconds a piece stays: the fewest whose time reaches the
     * lifetime. Deterministic: one correctly rounded division and a ceiling.
     */
    public long lifetimeUpdates(double deltaT) {
        return (long) Math.ceil(lifetime / deltaT);
    }

    /** The optional {@code debris} object of a level's {@code game} part; absent, the default. */
    static DebrisDef read(Fields game) {
        if (!game.has("debris")) {
            return DEFAULT;
        }
        Fields f = game.object("debris");
        int maxPieces = f.integer("maxPieces", DEFAULT_MAX_PIECES, 0, LARGEST_MAX_PIECES);
        double lifetime = f.number("lifetime", DEFAULT_LIFETIME, new Bound("> 0 and at most " + LONGEST_LIFETIME
                + " (seconds)", x -> x > 0.0 && x <= LONGEST_LIFETIME));
        f.finish();
        return new DebrisDef(maxPieces, lifetime);
    }
}
