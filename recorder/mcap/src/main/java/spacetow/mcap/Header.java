package spacetow.mcap;

/** The first record of every file: the profile (e.g. "ros2", or "" for none) and the writing library. */
public record Header(String profile, String library) implements McapRecord {
    public Header {
        Fields.text("profile", profile);
        Fields.text("library", library);
    }

    @Override
    public int opcode() {
        return Opcode.HEADER;
    }
}
