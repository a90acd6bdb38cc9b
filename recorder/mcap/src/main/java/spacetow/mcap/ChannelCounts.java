package spacetow.mcap;

import java.util.Arrays;
import java.util.Map;
import java.util.TreeMap;

/**
 * The channels a writer has written and how many messages each has had, by channel id in flat
 * arrays: a message costs an index, not a map lookup with a boxed key and count.
 */
final class ChannelCounts {
    private boolean[] known = new boolean[16];
    private long[] counts = new long[16];

    void add(int channelId) {
        if (channelId >= known.length) {
            int capacity = Math.max(channelId + 1, 2 * known.length);
            known = Arrays.copyOf(known, capacity);
            counts = Arrays.copyOf(counts, capacity);
        }
        known[channelId] = true;
    }

    boolean known(int channelId) {
        return channelId >= 0 && channelId < known.length && known[channelId];
    }

    /** Counts one message on a channel that is {@link #known}. */
    void count(int channelId) {
        counts[channelId]++;
    }

    /** Message count per channel id, for the channels that have messages, in id order. */
    Map<Integer, Long> nonZero() {
        Map<Integer, Long> out = new TreeMap<>();
        for (int id = 0; id < counts.length; id++) {
            if (counts[id] > 0) {
                out.put(id, counts[id]);
            }
        }
        return out;
    }
}
