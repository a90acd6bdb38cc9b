package spacetow.level;

/**
 * How much crash debris a level keeps: at most {@code maxPieces} pieces take part in an update;
 * beyond that the oldest (lowest engine ids, which are given out in creation order) leave the world
 * at the start of the update. Without the bound, a long session with many crashes fills the world
 * and every update gets slower.
 *
 * @param maxPieces the most debris pieces in the world during an update, 0 for none at all
 */
public record DebrisDef(int maxPieces) {
    /** Five wrecks of six pieces: more than any golden ever holds (so every golden is unchanged), and few enough that a pile of debris costs the update little. */
    public static final int DEFAULT_MAX_PIECES = 30;
    /** Above this, a level would keep so much debris that the bound no longer protects long play. */
    public static final int LARGEST_MAX_PIECES = 10_000;
    public static final DebrisDef DEFAULT = new DebrisDef(DEFAULT_MAX_PIECES);

    public DebrisDef {
        if (maxPieces < 0 || maxPieces > LARGEST_MAX_PIECES) {
            throw new IllegalArgumentException("maxPieces must be from 0 to " + LARGEST_MAX_PIECES + " but was " + maxPieces);
        }
    }

    /** The optional {@code debris} object of a level's {@code game} part; absent, the default. */
    static DebrisDef read(Fields game) {
        if (!game.has("debris")) {
            return DEFAULT;
        }
        Fields f = game.object("debris");
        DebrisDef debris = new DebrisDef(f.integer("maxPieces", DEFAULT_MAX_PIECES, 0, LARGEST_MAX_PIECES));
        f.finish();
        return debris;
    }
}
