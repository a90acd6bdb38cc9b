package spacetow.level;

/** How a scene body moves: never (static), by physics (dynamic), or only as scripted (kinematic). */
public enum BodyKind {
    STATIC("static"), DYNAMIC("dynamic"), KINEMATIC("kinematic");

    private final String fileName;

    BodyKind(String fileName) {
        this.fileName = fileName;
    }

    /** The {@code "type"} value in scene files. */
    public String fileName() {
        return fileName;
    }
}
