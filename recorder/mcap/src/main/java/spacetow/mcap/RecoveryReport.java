package spacetow.mcap;

import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;

/**
 * What {@link McapRecovery} got back and what it lost.
 *
 * @param recovered records written to the output, by type name (Schema, Channel, Message, Attachment, Metadata)
 * @param losses one line per loss: damaged or truncated regions, dropped chunks, orphaned messages
 * @param notes facts that lose nothing, e.g. a missing summary that was rebuilt
 * @param bytesLost input bytes that could not be attributed to an intact record
 * @param headerFound whether the input had an intact Header (otherwise an empty one was written)
 */
public record RecoveryReport(Map<String, Long> recovered, List<String> losses, List<String> notes, long bytesLost,
        boolean headerFound) {
    public RecoveryReport {
        // Sorted by type name, so that iteration order is the same on every run.
        recovered = Collections.unmodifiableMap(new TreeMap<>(recovered));
        losses = List.copyOf(losses);
        notes = List.copyOf(notes);
    }

    /** Whether every data record of the input made it into the output. */
    public boolean lossless() {
        return losses.isEmpty();
    }

    /** Whether nothing at all could be recovered: no Header and no data record. */
    public boolean nothingRecovered() {
        return !headerFound && recovered.values().stream().mapToLong(Long::longValue).sum() == 0;
    }

    /** Number of recovered records of a type ("Message", ...). */
    public long count(String type) {
        return recovered.getOrDefault(type, 0L);
    }
}
