// Placeholder replaced by the real command line below.
int main() { return 0; }
