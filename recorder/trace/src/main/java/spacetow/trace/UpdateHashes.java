package spacetow.trace;

import java.util.Arrays;

/**
 * The state hash a replay reached after each update, kept by update when asked for (upgrading a
 * trace rewrites its hashes) and not at all otherwise, so that a replay that only compares takes
 * no memory per update.
 */
final class UpdateHashes {
    private final boolean kept;
    private long[] hashes = new long[0];

    UpdateHashes(boolean kept) {
        this.kept = kept;
    }

    void put(long update, long hash) {
        if (!kept) {
            return;
        }
        if (update >= hashes.length) {
            hashes = Arrays.copyOf(hashes, (int) Math.max(update + 1, Math.min(Integer.MAX_VALUE - 8, 2L * hashes.length)));
        }
        hashes[(int) update] = hash;
    }

    /** Index k: the hash after update k (0 where not simulated), for updates 0 to {@code updates}; empty when not kept. */
    long[] all(long updates) {
        return kept ? Arrays.copyOf(hashes, (int) updates + 1) : new long[0];
    }
}
