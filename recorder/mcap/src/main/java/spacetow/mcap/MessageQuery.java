package spacetow.mcap;

import java.util.Collections;
import java.util.Set;
import java.util.TreeSet;

/**
 * Which messages to read: topics (empty: all) and the log-time range {@code [startTime, endTime)}
 * in unsigned nanoseconds, where {@code endTime == -1} (2^64-1 unsigned) means no upper bound.
 */
public record MessageQuery(Set<String> topics, long startTime, long endTime) {
    /** No upper bound on log time. */
    public static final long NO_END = -1L;

    public MessageQuery {
        topics = Collections.unmodifiableSet(new TreeSet<>(topics));
        if (endTime != NO_END && Long.compareUnsigned(startTime, endTime) > 0) {
            throw new IllegalArgumentException("startTime " + Long.toUnsignedString(startTime)
                    + " must not be after endTime " + Long.toUnsignedString(endTime));
        }
    }

    /** Every message. */
    public static MessageQuery all() {
        return new MessageQuery(Set.of(), 0, NO_END);
    }

    /** Whether a message at this log time is inside the range. */
    public boolean containsTime(long logTime) {
        return Long.compareUnsigned(logTime, startTime) >= 0
                && (endTime == NO_END || Long.compareUnsigned(logTime, endTime) < 0);
    }

    /** Whether the range {@code [first, last]} of log times overlaps the query's range. */
    public boolean overlaps(long first, long last) {
        return Long.compareUnsigned(last, startTime) >= 0
                && (endTime == NO_END || Long.compareUnsigned(first, endTime) < 0);
    }

    /** Whether the topic is wanted. */
    public boolean wantsTopic(String topic) {
        return topics.isEmpty() || topics.contains(topic);
    }
}
