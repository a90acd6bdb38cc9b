package spacetow.trace;

import java.io.IOException;
import spacetow.files.OutputFile;

/**
 * Puts a completed recording in place: in format 2 on the writer's thread once the footer is
 * written ({@link BackgroundMcapWriter.Completion}), which syncs the file, then renames it over
 * the output and syncs the folder, so the recording's own thread spends neither time nor system
 * calls on it; in format 1, whose writer has no thread, {@link #finish} does it on the recording's
 * thread. The durability promise is the same either way: the file is synced before it is renamed.
 *
 * <p>A failure to sync is the writer's failure (the partial file is kept for recovery, as after
 * any write failure); a failure to rename (an output replaced by a directory meanwhile) is kept
 * here and thrown by {@link #finish} as it is, as a commit on the recording's thread would throw it.
 */
final class TraceCommit implements BackgroundMcapWriter.Completion {
    private final OutputFile out;
    /** Written by the writer's thread before it ends; read by {@link #finish} after it was joined. */
    private boolean committed;
    private IOException failure;

    TraceCommit(OutputFile out) {
        this.out = out;
    }

    @Override
    public void complete() throws IOException {
        out.sync();
        try {
            out.commit();
            committed = true;
        } catch (IOException e) {
            failure = e;
        }
    }

    /** After the recording's writer has finished: commits unless the writer's thread did, or throws what stopped it. */
    void finish() throws IOException {
        if (failure != null) {
            throw failure;
        }
        if (!committed) {
            out.commit();
        }
    }
}
