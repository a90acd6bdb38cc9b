package spacetow.mcap;

import java.util.List;

/**
 * What {@link McapDoctor} found: every problem as one line ("offset 8123: Chunk: CRC mismatch
 * ..."), and figures about the file it checked.
 */
public record DoctorReport(List<String> problems, long records, long chunks, long messages) {
    public DoctorReport {
        problems = List.copyOf(problems);
    }

    /** Whether the file passed every check. */
    public boolean ok() {
        return problems.isEmpty();
    }
}
