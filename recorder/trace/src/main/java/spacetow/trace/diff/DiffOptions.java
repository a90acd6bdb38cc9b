package spacetow.trace.diff;

import java.util.List;
import java.util.Set;
import java.util.TreeSet;

/**
 * How {@link TraceDiff} compares: the value tolerance, whether run metadata differences make the
 * traces differ ({@code --strict-metadata}; otherwise they are reported in their own section
 * only), and metadata fields to leave out altogether ({@code --ignore}: a key such as {@code seed}
 * or a member such as {@code world_config.iterations}).
 */
public record DiffOptions(Tolerance tolerance, boolean strictMetadata, Set<String> ignore) {
    public DiffOptions {
        ignore = new TreeSet<>(ignore);
    }

    /** What goldens are held to: the same bits and the same metadata. */
    public static DiffOptions strictExact() {
        return new DiffOptions(Tolerance.exact(), true, Set.of());
    }

    public static DiffOptions of(Tolerance tolerance, boolean strictMetadata, List<String> ignore) {
        return new DiffOptions(tolerance, strictMetadata, ignore == null ? Set.of() : new TreeSet<>(ignore));
    }

    /** Whether the metadata field {@code field} ("seed", "world_config.iterations") is left out. */
    boolean ignored(String field) {
        if (ignore.contains(field)) {
            return true;
        }
        int dot = field.indexOf('.');
        return dot > 0 && ignore.contains(field.substring(0, dot));
    }
}
