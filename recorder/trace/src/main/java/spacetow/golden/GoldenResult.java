package spacetow.golden;

import java.nio.file.Path;
import spacetow.trace.diff.DiffReport;

/**
 * The verification of one golden.
 *
 * @param entry the manifest entry
 * @param status the verdict
 * @param updates updates compared (0 when the golden could not be replayed)
 * @param summary one line for the table: "ok", or the first divergence or problem
 * @param details the full explanation for a failure: the bounded diff report and the commands to
 *     reproduce, inspect and (on purpose) accept it; "" when ok
 * @param report the diff of the golden against the fresh run, when one was made, else null
 * @param millis wall time taken (reporting only)
 * @param fresh where the fresh recording was left (a pending golden, or target/golden-actual/ in
 *     CI), or null when none was kept
 */
public record GoldenResult(GoldenEntry entry, Status status, long updates, String summary, String details,
        DiffReport report, long millis, Path fresh) {

    /** What verification concluded. */
    public enum Status {
        /** The fresh run is bit-identical to the golden. */
        OK,
        /** The fresh run differs from the golden. */
        DIVERGED,
        /** The manifest lists a golden that is not in golden/ (in CI: nothing is recorded). */
        MISSING,
        /** The manifest lists a golden that is not in golden/; it was recorded as pending. */
        NEW,
        /** The golden, its script or its level cannot be read. */
        BROKEN
    }

    public boolean ok() {
        return status == Status.OK;
    }
}
