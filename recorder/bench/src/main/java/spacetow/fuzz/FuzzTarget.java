package spacetow.fuzz;

import java.util.List;

/**
 * Something fuzzed: valid inputs to mutate, what reading one means, and the one exception type
 * its documentation promises for bad input.
 */
public interface FuzzTarget {
    /** A short name for reports and the command line. */
    String name();

    /** Valid inputs the mutations start from. */
    List<byte[]> corpus();

    /** Whether the token-level edits of text formats apply. */
    boolean text();

    /** Reads {@code data} the way the product does, fully. */
    void exercise(byte[] data) throws Exception;

    /** Whether {@code failure} is the documented rejection of bad input. */
    boolean documented(Throwable failure);
}
